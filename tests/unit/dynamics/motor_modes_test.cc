// dynamics/motor_modes.h SolveMotorModes: Spong's elastic joint with motor inertia B, against
// its closed forms (1 DoF; K = λ·M with B = β·M), against an independent nonsymmetric solve of
// the deflection equation δ̈ = −(M⁻¹ + B⁻¹) K δ and of 𝕄⁻¹𝕂, and its refusals of a bad B.
#include "dynamics/motor_modes.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/errors.h"
#include "dynamics/modes.h"

namespace xstiff {
namespace {

// a 3 x 3 inertia with off-diagonal terms, as a chain's M has
Eigen::MatrixXd CoupledInertia() {
  Eigen::MatrixXd A(3, 3);
  A << 1.0, 0.3, -0.2, 0.1, 0.8, 0.4, -0.3, 0.2, 0.9;
  return A * A.transpose() + 0.2 * Eigen::MatrixXd::Identity(3, 3);
}

// the block matrices of the 2n system
Eigen::MatrixXd BigMass(const Eigen::MatrixXd& M, const Eigen::MatrixXd& B) {
  const int n = static_cast<int>(M.rows());
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  big.topLeftCorner(n, n) = M;
  big.bottomRightCorner(n, n) = B;
  return big;
}
Eigen::MatrixXd BigStiffness(const Eigen::MatrixXd& K) {
  const int n = static_cast<int>(K.rows());
  Eigen::MatrixXd big(2 * n, 2 * n);
  big << K, -K, -K, K;
  return big;
}

// the real parts of a general matrix's eigenvalues, ascending (its imaginary parts checked ~0)
std::vector<double> SortedRealEigenvalues(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
  std::vector<double> values;
  for (int i = 0; i < A.rows(); ++i) {
    EXPECT_LT(std::abs(solver.eigenvalues()[i].imag()), 1e-9 * (1 + std::abs(solver.eigenvalues()[i].real())));
    values.push_back(solver.eigenvalues()[i].real());
  }
  std::sort(values.begin(), values.end());
  return values;
}

TEST(MotorModes, OneJointIsTheTwoMassSpringClosedForm) {
  const double m = 2, b = 0.5, k = 30;  // kg·m², kg·m², N·m/rad
  const MotorModes modes = SolveMotorModes(Eigen::MatrixXd::Constant(1, 1, k), Eigen::MatrixXd::Constant(1, 1, m),
                                           Eigen::MatrixXd::Constant(1, 1, b));
  ASSERT_EQ(modes.lambda.size(), 2);
  EXPECT_EQ(modes.zero_modes, 1);
  EXPECT_TRUE(modes.zero[0]);
  EXPECT_EQ(modes.lambda[0], 0);  // exactly: reported as rigid
  EXPECT_EQ(modes.omega[0], 0);
  EXPECT_NEAR(modes.lambda[1], k * (1 / m + 1 / b), 1e-12 * k * (1 / m + 1 / b));  // 75 1/s²
  // the rigid mode moves link and motor together; the other keeps m q + b θ = 0
  EXPECT_NEAR(modes.xi(0, 0), modes.xi(1, 0), 1e-12);
  EXPECT_NEAR(m * modes.xi(0, 1) + b * modes.xi(1, 1), 0, 1e-12);
  // mass-normalised: m q² + b θ² = 1
  EXPECT_NEAR(m * std::pow(modes.xi(0, 1), 2) + b * std::pow(modes.xi(1, 1), 2), 1, 1e-12);
}

// K = λ·M, B = β·M: q = v, θ = c·v gives ω² = λ(1 − c) and β c ω² = λ(c − 1), so c = −1/β and
// every non-zero mode has ω² = λ(1 + 1/β); c = 1 (q = θ) is the n rigid modes.
TEST(MotorModes, ScaledStiffnessAndScaledMotorInertiaShareOneFrequency) {
  const Eigen::MatrixXd M = CoupledInertia();
  const double lambda = 50;
  for (double beta : {0.5, 4.0}) {
    const MotorModes modes = SolveMotorModes(lambda * M, M, beta * M);
    ASSERT_EQ(modes.lambda.size(), 6);
    EXPECT_EQ(modes.zero_modes, 3) << beta;
    const double expected = lambda * (1 + 1 / beta);  // 150 for β = 0.5
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(modes.zero[i]);
      EXPECT_EQ(modes.lambda[i], 0);
      EXPECT_TRUE(modes.xi.col(i).head(3).isApprox(modes.xi.col(i).tail(3), 1e-9)) << "q = θ";
    }
    for (int i = 3; i < 6; ++i) {
      EXPECT_FALSE(modes.zero[i]);
      EXPECT_NEAR(modes.lambda[i], expected, 1e-10 * expected) << beta;
      EXPECT_TRUE((-beta * modes.xi.col(i).tail(3)).isApprox(modes.xi.col(i).head(3), 1e-9)) << "θ = −q/β";
    }
    EXPECT_LT(NonZeroFrequencySpread(modes), 1e-10);
  }
}

// A diagonal B against the coupled M: B is not a multiple of M, so μ = (M⁻¹ + B⁻¹)⁻¹ is not,
// and K = λ·M splits into several frequencies. Checked two independent ways: the deflection
// equation's (M⁻¹ + B⁻¹) K and the whole 𝕄⁻¹𝕂, both by a general (nonsymmetric) solve.
TEST(MotorModes, DiagonalMotorInertiaSplitsAsTheDeflectionEquationSays) {
  const Eigen::MatrixXd M = CoupledInertia();
  const Eigen::MatrixXd K = 50 * M;
  const Eigen::MatrixXd B = Eigen::Vector3d(0.05, 0.2, 0.8).asDiagonal();
  const MotorModes modes = SolveMotorModes(K, M, B);
  EXPECT_EQ(modes.zero_modes, 3);

  const std::vector<double> deflection = SortedRealEigenvalues((M.inverse() + B.inverse()) * K);
  const std::vector<double> whole = SortedRealEigenvalues(BigMass(M, B).inverse() * BigStiffness(K));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(modes.lambda[3 + i], deflection[i], 1e-9 * deflection[i]);
    EXPECT_NEAR(modes.lambda[3 + i], whole[3 + i], 1e-9 * whole[3 + i]);
    EXPECT_NEAR(whole[i], 0, 1e-9 * whole[5]);  // the general solve's rigid modes, to round-off
  }
  // they split, and more than round-off: the slowest and fastest differ by a factor above 2
  EXPECT_GT(NonZeroFrequencySpread(modes), 0.5);
  EXPECT_GT(modes.omega[5], 2 * modes.omega[3]);
  // every mode solves 𝕂 ξ = λ 𝕄 ξ, and the set is 𝕄-orthonormal
  const Eigen::MatrixXd M_big = BigMass(M, B), K_big = BigStiffness(K);
  EXPECT_TRUE((modes.xi.transpose() * M_big * modes.xi).isApprox(Eigen::MatrixXd::Identity(6, 6), 1e-9));
  const Eigen::MatrixXd residual = K_big * modes.xi - M_big * modes.xi * modes.lambda.asDiagonal();
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9 * modes.lambda.maxCoeff());
}

// Motors that barely move (B → ∞) leave the link spring against a fixed θ: Eq. (3), λ M ζ = K ζ.
TEST(MotorModes, HeavyMotorsGiveTheLinkSideModesOfEquation3) {
  const Eigen::MatrixXd M = CoupledInertia();
  Eigen::MatrixXd K(3, 3);
  K << 40, 5, 0, 5, 20, -3, 0, -3, 10;
  const MotorModes modes = SolveMotorModes(K, M, 1e6 * Eigen::MatrixXd::Identity(3, 3));
  const Modes link = SolveModes(K, M);
  EXPECT_EQ(modes.zero_modes, 3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(modes.lambda[3 + i], link.lambda[i], 1e-5 * link.lambda[i]);
}

// Gravity on the link side stiffens (or softens) the rigid motion: no zero mode is left. One
// joint: det([k + g − m ω², −k; −k, k − b ω²]) = m b ω⁴ − (b (k + g) + m k) ω² + g k = 0.
TEST(MotorModes, GravityOnTheLinkTakesAwayTheRigidMode) {
  const double m = 1.2, b = 0.3, k = 40;
  for (double g : {6.0, -6.0}) {  // hanging, and inverted (unstable)
    const MotorModes modes = SolveMotorModes(Eigen::MatrixXd::Constant(1, 1, k), Eigen::MatrixXd::Constant(1, 1, m),
                                             Eigen::MatrixXd::Constant(1, 1, b), Eigen::MatrixXd::Constant(1, 1, g));
    const double p = (b * (k + g) + m * k) / (m * b), r = g * k / (m * b);
    const double root = std::sqrt(p * p - 4 * r);
    EXPECT_EQ(modes.zero_modes, 0) << g;
    EXPECT_NEAR(modes.lambda[0], (p - root) / 2, 1e-9 * p) << g;
    EXPECT_NEAR(modes.lambda[1], (p + root) / 2, 1e-9 * p) << g;
  }
  const MotorModes inverted = SolveMotorModes(Eigen::MatrixXd::Constant(1, 1, k), Eigen::MatrixXd::Constant(1, 1, m),
                                              Eigen::MatrixXd::Constant(1, 1, b), Eigen::MatrixXd::Constant(1, 1, -6.0));
  EXPECT_TRUE(std::isnan(inverted.omega[0]));
  EXPECT_TRUE(std::isnan(NonZeroFrequencySpread(inverted)));
}

// A direction K does not stiffen lets link and motor each move freely in it: one more zero mode.
TEST(MotorModes, ASingularStiffnessAddsZeroModes) {
  const Eigen::MatrixXd M = CoupledInertia();
  const Eigen::MatrixXd K = Eigen::Vector3d(30, 0, 12).asDiagonal();
  const MotorModes modes = SolveMotorModes(K, M, 0.5 * M);
  EXPECT_EQ(modes.zero_modes, 4);
  EXPECT_FALSE(modes.zero[4]);
  EXPECT_GT(modes.lambda[4], 1);
}

void ExpectRefused(const Eigen::MatrixXd& B, const std::string& words) {
  const Eigen::Matrix2d M = (Eigen::Matrix2d() << 1.4, 0.45, 0.45, 0.18).finished();
  try {
    SolveMotorModes(50 * M, M, B);
    ADD_FAILURE() << "accepted B =\n" << B;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(MotorModes, ABadMotorInertiaIsRefused) {
  ExpectRefused((Eigen::Matrix2d() << 1, 0, 0, -0.1).finished(), "not positive definite (smallest eigenvalue -0.1)");
  ExpectRefused(Eigen::Matrix2d::Zero(), "not positive definite (smallest eigenvalue 0)");
  ExpectRefused((Eigen::Matrix2d() << 1, 2, 2, 1).finished(), "not positive definite (smallest eigenvalue -1)");
  ExpectRefused((Eigen::Matrix2d() << 1, 0.2, 0, 1).finished(), "not symmetric");
  ExpectRefused(Eigen::Matrix3d::Identity(), "expected 2 x 2");
  ExpectRefused(Eigen::MatrixXd::Identity(2, 1), "got 2 x 1");
  ExpectRefused((Eigen::Matrix2d() << 1, 0, 0, std::nan("")).finished(), "finite");
  // K and M of different sizes
  EXPECT_THROW(SolveMotorModes(Eigen::Matrix3d::Identity(), Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Identity()),
               InputError);
}

}  // namespace
}  // namespace xstiff
