// models/shoulder_arm.xml against Table 2 and the mass-matrix pattern of paper §5.2:
// M(q0) = [* 0 0; 0 * *; 0 * *] at q0 = [0, 0, π/2], so K = λ·M(q0) couples joints 2-3 only.
// In this geometry the pattern holds in every pose, not only at q0.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynamics/rigid_body.h"
#include "ocp_support.h"

namespace xstiff::test {
namespace {

class ShoulderArmTest : public ::testing::Test {
 protected:
  void SetUp() override { m_ = LoadModel(ShoulderArmPath()); }
  Eigen::MatrixXd M(const Eigen::Vector3d& q) {
    DataPtr d = MakeData(m_.get());
    return MassMatrix(m_.get(), d.get(), q);
  }
  ModelPtr m_;
};

TEST_F(ShoulderArmTest, TableTwoParameters) {
  ASSERT_EQ(m_->nv, 3);
  const double mass[3] = {4.6, 4.6, 5.0};
  const double inertia[3][3] = {{0.028, 0.0457, 0.0457}, {0.028, 0.0457, 0.0457}, {0.03, 0.0497, 0.0497}};
  for (int b = 1; b <= 3; ++b) {
    EXPECT_DOUBLE_EQ(m_->body_mass[b], mass[b - 1]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m_->body_inertia[3 * b + k], inertia[b - 1][k], 1e-12);
  }
  EXPECT_GE(mj_name2id(m_.get(), mjOBJ_SITE, "ee"), 0);
}

TEST_F(ShoulderArmTest, MassMatrixDecouplesJointOneAtRestPose) {
  const Eigen::MatrixXd M0 = M(Eigen::Vector3d(0, 0, M_PI / 2));
  for (int i = 1; i < 3; ++i) {
    EXPECT_LT(std::abs(M0(0, i)), 1e-12) << "M(0," << i << ")";
    EXPECT_LT(std::abs(M0(i, 0)), 1e-12) << "M(" << i << ",0)";
  }
  EXPECT_GT(std::abs(M0(1, 2)), 0.1);  // the one coupling pair K = λ·M(q0) keeps
  // the forearm up: M11 = J1xx + J2xx + J3yy + m3·0.17² (rotation about the upper-arm axis)
  EXPECT_NEAR(M0(0, 0), 0.028 + 0.028 + 0.0497 + 5 * 0.17 * 0.17, 1e-12);
}

TEST_F(ShoulderArmTest, PatternHoldsInEveryPose) {
  // joints 2 and 3 turn about axes normal to the plane that holds joint 1's axis and every
  // link, and each body is symmetric about that plane: M12 = M13 = 0 for any q (M does not
  // depend on q1, the first joint, at all)
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd Mq = M(Eigen::Vector3d(angle(rng), angle(rng), angle(rng)));
    EXPECT_LT((Mq.block<1, 2>(0, 1).cwiseAbs().maxCoeff()), 1e-12);
  }
}

}  // namespace
}  // namespace xstiff::test
