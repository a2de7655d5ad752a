// The double pendulum of Table 1 against the closed-form planar double-pendulum dynamics.
#include <gtest/gtest.h>

#include <random>

#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "test_support.h"

namespace xstiff {
namespace {

constexpr double m1 = 5.0, m2 = 4.6, J1 = 0.0453, J2 = 0.0492, l1 = 0.34, l2 = 0.34;
constexpr double c1 = l1 / 2, c2 = l2 / 2;  // COM at mid-link (docs/models.md)

// Planar double pendulum, relative joint angles, J about the COM.
Eigen::Matrix2d ClosedFormM(double q2) {
  Eigen::Matrix2d M;
  M(0, 0) = J1 + m1 * c1 * c1 + J2 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q2));
  M(0, 1) = M(1, 0) = J2 + m2 * (c2 * c2 + l1 * c2 * std::cos(q2));
  M(1, 1) = J2 + m2 * c2 * c2;
  return M;
}

// g(q) for q = 0 hanging down, angles about +y (x = l sin q, z = −l cos q).
Eigen::Vector2d ClosedFormGravity(double q1, double q2) {
  const double g = 9.81;
  return {g * ((m1 * c1 + m2 * l1) * std::sin(q1) + m2 * c2 * std::sin(q1 + q2)), g * m2 * c2 * std::sin(q1 + q2)};
}

class DoublePendulumModel : public ::testing::Test {
 protected:
  ModelPtr m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
  DataPtr d = MakeData(m.get());
};

TEST_F(DoublePendulumModel, MassMatrixMatchesClosedFormAtRandomConfigurations) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d q(angle(rng), angle(rng));
    const Eigen::MatrixXd M = MassMatrix(m.get(), d.get(), q);
    const Eigen::Matrix2d expected = ClosedFormM(q[1]);
    EXPECT_LT((M - expected).norm() / expected.norm(), 1e-9) << "q = " << q.transpose();
  }
}

TEST_F(DoublePendulumModel, GravityTorqueAndStiffnessMatchClosedForm) {
  const Eigen::Vector2d q(0.3, -0.7);
  const Eigen::VectorXd g = GravityTorque(m.get(), d.get(), q);
  EXPECT_LT((g - ClosedFormGravity(q[0], q[1])).norm(), 1e-9);
  // G = ∂g/∂q at the hanging equilibrium (measured.md: ≈ [[31.35, 7.67], [7.67, 7.67]])
  const Eigen::MatrixXd G = GravityStiffness(m.get(), d.get(), Eigen::Vector2d::Zero());
  const double g0 = 9.81;
  Eigen::Matrix2d expected;
  expected << g0 * (m1 * c1 + m2 * l1 + m2 * c2), g0 * m2 * c2, g0 * m2 * c2, g0 * m2 * c2;
  EXPECT_LT((G - expected).norm(), 1e-6);
}

TEST_F(DoublePendulumModel, HasTheEndEffectorSiteAtTheTipAndNoDampingOrContacts) {
  const int ee = RequireSite(m.get(), "ee");
  mju_zero(d->qpos, m->nq);
  mj_forward(m.get(), d.get());
  EXPECT_NEAR(d->site_xpos[3 * ee + 2], -(l1 + l2), 1e-12);
  for (int i = 0; i < m->nv; ++i) {
    EXPECT_EQ(m->dof_damping[i], 0);
    EXPECT_EQ(m->dof_armature[i], 0);
    EXPECT_EQ(m->dof_frictionloss[i], 0);
  }
  for (int g = 0; g < m->ngeom; ++g) EXPECT_EQ(m->geom_contype[g] & m->geom_conaffinity[g], 0);
}

}  // namespace
}  // namespace xstiff
