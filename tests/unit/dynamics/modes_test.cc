// dynamics/modes.h SolveSubsetModes: a subset of the joints with the law on it, the rest held
// or free, against the closed forms of the double pendulum (Table 1) and against the whole
// system it stands for.
#include "dynamics/modes.h"

#include <cmath>

#include <gtest/gtest.h>

#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "test_support.h"

namespace xstiff {
namespace {

// Table 1's double pendulum (models/double_pendulum.xml): link masses, centres at mid-link,
// inertias about the centres around the hinge axis
constexpr double m1 = 5, m2 = 4.6, l1 = 0.34, c1 = 0.17, c2 = 0.17, J1 = 0.0453, J2 = 0.0492;

// M(q) of a planar double pendulum in closed form
Eigen::Matrix2d PendulumM(double q2) {
  Eigen::Matrix2d M;
  M(0, 0) = m1 * c1 * c1 + J1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q2)) + J2;
  M(0, 1) = M(1, 0) = m2 * (c2 * c2 + l1 * c2 * std::cos(q2)) + J2;
  M(1, 1) = m2 * c2 * c2 + J2;
  return M;
}

TEST(SubsetModes, DoublePendulumDistalJointAloneHeldAndFreeMatchClosedForms) {
  const ModelPtr m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
  DataPtr d = MakeData(m.get());
  const double q2 = 0.4, lambda = 50;
  const Eigen::MatrixXd M = MassMatrix(m.get(), d.get(), Eigen::Vector2d(0.3, q2));
  ASSERT_TRUE(M.isApprox(Eigen::MatrixXd(PendulumM(q2)), 1e-9)) << M;

  // K = λ·M_22 on joint2 alone (scaled_inertia with joints: [joint2])
  const Eigen::MatrixXd K = Eigen::MatrixXd::Constant(1, 1, lambda * M(1, 1));
  const SubsetModes s = SolveSubsetModes(K, M, {1});
  // held: ω² = λ
  EXPECT_NEAR(s.held.lambda[0], lambda, 1e-9);
  // free: joint1 swings back, S = M22 − M12²/M11, ω² = λ·M22 / S
  const double S = M(1, 1) - M(0, 1) * M(0, 1) / M(0, 0);
  EXPECT_NEAR(s.S(0, 0), S, 1e-12);
  EXPECT_NEAR(s.free.lambda[0], lambda * M(1, 1) / S, 1e-9);
  EXPECT_GT(s.free.omega[0], 1.5 * s.held.omega[0]);  // 14.7 against 7.07 rad/s at q2 = 0
  EXPECT_FALSE(s.free_every_dof);
  // the coupling: |M12| / √(M11·M22)
  EXPECT_NEAR(s.coupling, M(0, 1) / std::sqrt(M(0, 0) * M(1, 1)), 1e-12);
  EXPECT_EQ(s.coupling_a, 1);
  EXPECT_EQ(s.coupling_b, 0);
}

// The Schur complement stands for the whole system with no spring on b: its modes are the
// non-zero modes of λ M ζ = (K ⊕ 0) ζ; b's own are λ = 0 (free motion).
TEST(SubsetModes, FreeModesAreTheWholeSystemsNonZeroModes) {
  Eigen::MatrixXd A(3, 3);
  A << 1.0, 0.3, -0.2, 0.1, 0.8, 0.4, -0.3, 0.2, 0.9;
  const Eigen::MatrixXd M = A * A.transpose() + 0.5 * Eigen::MatrixXd::Identity(3, 3);
  Eigen::MatrixXd K(2, 2);
  K << 40, 5, 5, 20;
  const SubsetModes s = SolveSubsetModes(K, M, {2, 0});  // a in a chosen order, not sorted

  Eigen::MatrixXd K_full = Eigen::MatrixXd::Zero(3, 3);
  const int a[] = {2, 0};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) K_full(a[r], a[c]) = K(r, c);
  }
  const Modes whole = SolveModes(K_full, M);
  EXPECT_NEAR(whole.lambda[0], 0, 1e-9);
  EXPECT_NEAR(s.free.lambda[0], whole.lambda[1], 1e-9 * whole.lambda[1]);
  EXPECT_NEAR(s.free.lambda[1], whole.lambda[2], 1e-9 * whole.lambda[2]);
  // the same solve with a gravity stiffness of zero takes the whole-system path
  const SubsetModes g = SolveSubsetModes(K, M, {2, 0}, Eigen::MatrixXd::Zero(3, 3));
  EXPECT_TRUE(g.free_every_dof);
  ASSERT_EQ(g.free.lambda.size(), 3);
  EXPECT_NEAR(g.free.lambda[2], s.free.lambda[1], 1e-9 * s.free.lambda[1]);
  // K = λ·M_aa is one frequency when held, several when free
  Eigen::MatrixXd M_aa(2, 2);
  M_aa << M(2, 2), M(2, 0), M(0, 2), M(0, 0);
  const SubsetModes scaled = SolveSubsetModes(50 * M_aa, M, {2, 0});
  EXPECT_LT(FrequencySpread(scaled.held), 1e-12);
  EXPECT_GT(FrequencySpread(scaled.free), 1e-3);
}

TEST(SubsetModes, AnInertiallyIndependentSubsetIsTheSameHeldOrFree) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3, 3);
  M << 2, 0.5, 0, 0.5, 1, 0, 0, 0, 3;  // joint 2 uncoupled from 0 and 1
  const SubsetModes s = SolveSubsetModes(Eigen::MatrixXd::Constant(1, 1, 12), M, {2});
  EXPECT_EQ(s.coupling, 0);
  EXPECT_NEAR(s.held.lambda[0], 4, 1e-12);
  EXPECT_NEAR(s.free.lambda[0], 4, 1e-12);
  // every joint taking part: no rest, S = M
  const SubsetModes all = SolveSubsetModes(Eigen::MatrixXd::Identity(3, 3), M, {0, 1, 2});
  EXPECT_EQ(all.coupling_b, -1);
  EXPECT_TRUE(all.S.isApprox(M));
}

TEST(SubsetModes, FrequencySpreadIsTheMetricsDefinition) {
  Modes modes;
  modes.omega = Eigen::Vector3d(1, 2, 3);
  EXPECT_DOUBLE_EQ(FrequencySpread(modes), 1.0);  // (3 − 1) / 2
  modes.omega[0] = std::nan("");
  EXPECT_TRUE(std::isnan(FrequencySpread(modes)));
}

}  // namespace
}  // namespace xstiff
