// Law uncoupled_twin on the double pendulum, against closed forms: K_c = λ·M(q0) with M from
// the planar double-pendulum formula (as in model_test.cc), and each twin's defining equality.
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "model/model.h"
#include "scenario/scenario.h"
#include "scenario_fixture.h"
#include "stiffness/law_registry.h"
#include "stiffness/stiffness_builder.h"
#include "stiffness/uncoupled_twin_law.h"
#include "test_support.h"

namespace xstiff {
namespace {

constexpr double m1 = 5.0, m2 = 4.6, J1 = 0.0453, J2 = 0.0492, l1 = 0.34, l2 = 0.34;
constexpr double c1 = l1 / 2, c2 = l2 / 2;  // COM at mid-link (docs/models.md)
constexpr double kLambda = 50;              // 1/s², the paper's K = 50·M(q0)

// Planar double pendulum, relative joint angles, J about the COM.
Eigen::Matrix2d ClosedFormM(double q2) {
  Eigen::Matrix2d M;
  M(0, 0) = J1 + m1 * c1 * c1 + J2 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q2));
  M(0, 1) = M(1, 0) = J2 + m2 * (c2 * c2 + l1 * c2 * std::cos(q2));
  M(1, 1) = J2 + m2 * c2 * c2;
  return M;
}

// Squared modal frequencies of K v = ω² M v, ascending.
Eigen::VectorXd SquaredFrequencies(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(K, M, Eigen::EigenvaluesOnly).eigenvalues();
}

class PendulumTwin : public ::testing::Test {
 protected:
  // K of the twin `match` of 50·M(q_ref), the run starting at q_initial with qd_initial.
  Eigen::MatrixXd TwinK(TwinMatch match, const std::vector<double>& q_initial, const std::vector<double>& qd_initial,
                        std::vector<double> q_ref = {}, std::vector<double> direction = {}) {
    StiffnessSpec spec;
    spec.law = "uncoupled_twin";
    spec.q_ref = std::move(q_ref);
    spec.params = UncoupledTwinParams{kLambda, match, std::move(direction)};
    const BuiltStiffness built = BuildStiffness(m.get(), spec, q_initial, qd_initial);
    EXPECT_TRUE(built.law->IsConstant());
    return built.K_ref;
  }
  ModelPtr m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
  const Eigen::MatrixXd K_c = kLambda * ClosedFormM(0);  // the coupled K at q0 = [0, 0]
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
};

// The paper's unfair fight in numbers: the distal spring of 50·M(q0) is 9.1, not 50.
TEST_F(PendulumTwin, DiagonalTwinIsTheCoupledDiagonalWithoutTheCrossTerms) {
  const Eigen::MatrixXd K = TwinK(TwinMatch::kDiagonal, {0, 0}, {3, -2});
  EXPECT_NEAR(K(0, 0), K_c(0, 0), 1e-9);
  EXPECT_NEAR(K(1, 1), K_c(1, 1), 1e-9);
  EXPECT_NEAR(K(1, 1), 9.107, 1e-3);  // 50·(J2 + m2·c2²)
  EXPECT_EQ(K(0, 1), 0);
  EXPECT_EQ(K(1, 0), 0);
}

TEST_F(PendulumTwin, FrobeniusTwinHasTheCoupledNorm) {
  const Eigen::MatrixXd K = TwinK(TwinMatch::kFrobenius, {0, 0}, {});
  EXPECT_NEAR((K - K(0, 0) * I).norm(), 0, 1e-12);
  EXPECT_NEAR(K.norm(), K_c.norm(), 1e-9 * K_c.norm());
}

// K_c = λM has every ω² = λ; the twin's lowest mode is √λ too, its other one faster.
TEST_F(PendulumTwin, LowestFrequencyTwinHasTheCoupledLowestModeAtSqrtLambda) {
  const Eigen::MatrixXd M = ClosedFormM(0);
  const Eigen::MatrixXd K = TwinK(TwinMatch::kLowestFrequency, {0, 0}, {});
  EXPECT_NEAR((K - K(0, 0) * I).norm(), 0, 1e-12);
  const Eigen::VectorXd omega2 = SquaredFrequencies(K, M);
  EXPECT_NEAR(std::sqrt(omega2(0)), std::sqrt(kLambda), 1e-9);
  EXPECT_GT(omega2(1), 2 * kLambda);
  // k = λ·λmax(M), with λmax(M) of the closed-form 2 x 2
  const double tr = M.trace(), det = M.determinant();
  EXPECT_NEAR(K(0, 0), kLambda * (tr + std::sqrt(tr * tr - 4 * det)) / 2, 1e-9);
}

// Equal ½dᵀKd for the initial deflection d = q(0) − q_ref; Fig. 2 starts at q_ref, so d is
// the initial velocity's direction; a given direction overrides both.
TEST_F(PendulumTwin, EnergyTwinStoresTheCoupledEnergyAtTheInitialDeflection) {
  const Eigen::Vector2d d(0.3, -0.2);
  const Eigen::MatrixXd K = TwinK(TwinMatch::kEnergy, {0.3, -0.2}, {}, {0, 0});
  EXPECT_NEAR((K - K(0, 0) * I).norm(), 0, 1e-12);
  EXPECT_NEAR(0.5 * d.dot(K * d), 0.5 * d.dot(K_c * d), 1e-9);

  const Eigen::Vector2d v(3, -2);
  const Eigen::MatrixXd K_v = TwinK(TwinMatch::kEnergy, {0, 0}, {3, -2});
  EXPECT_NEAR(v.dot(K_v * v), v.dot(K_c * v), 1e-9);
  EXPECT_NEAR(K_v(0, 0), v.dot(K_c * v) / v.squaredNorm(), 1e-9);

  const Eigen::MatrixXd K_e1 = TwinK(TwinMatch::kEnergy, {0, 0}, {3, -2}, {}, {1, 0});
  EXPECT_NEAR(K_e1(0, 0), K_c(0, 0), 1e-9);
}

TEST_F(PendulumTwin, EnergyTwinWithoutADirectionOrAnotherTwinWithOneIsRefused) {
  try {
    TwinK(TwinMatch::kEnergy, {0, 0}, {});
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("give direction"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TwinK(TwinMatch::kFrobenius, {0, 0}, {}, {}, {1, 0}), InputError);
  EXPECT_THROW(TwinK(TwinMatch::kEnergy, {0, 0}, {}, {}, {0, 0}), InputError);
  EXPECT_THROW(TwinK(TwinMatch::kEnergy, {0, 0}, {}, {}, {1, 0, 0}), InputError);
}

// The pure functions on a matrix whose answers are known by hand.
TEST(TwinFunctions, MatchClosedFormsOnAHandMatrix) {
  Eigen::MatrixXd K_c(2, 2), M(2, 2);
  K_c << 4, 1, 1, 2;
  M << 2, 0, 0, 1;
  EXPECT_EQ(DiagonalTwin(K_c), (Eigen::MatrixXd(2, 2) << 4, 0, 0, 2).finished());
  EXPECT_NEAR(EnergyTwinStiffness(K_c, Eigen::Vector2d(1, 1)), (4 + 2 + 2) / 2.0, 1e-12);
  EXPECT_NEAR(FrobeniusTwinStiffness(K_c), std::sqrt(16 + 1 + 1 + 4) / std::sqrt(2.0), 1e-12);
  // M⁻¹K_c = [[2, 0.5], [1, 2]]: ω² = 2 ± √0.5; λmax(M) = 2
  EXPECT_NEAR(LowestFrequencyTwinStiffness(K_c, M), (2 - std::sqrt(0.5)) * 2, 1e-12);
}

}  // namespace
}  // namespace xstiff
