// The taped a(x) and its derivatives (ocp/taped_acceleration.h) against the closed-form
// double pendulum (complex-step references, ocp_support.h), and on the shoulder arm and the
// 7-joint Panda against MuJoCo's central and second differences.
#include "ocp/taped_acceleration.h"

#include <random>

#include <gtest/gtest.h>

#include "ocp_support.h"

namespace xstiff::test {
namespace {

using TapedAccelerationTest = MujocoTest;

const Eigen::Matrix2d kCrossK = (Eigen::Matrix2d() << 71.0, 22.0, 22.0, 9.0).finished();

TEST_F(TapedAccelerationTest, ValuesJacobianAndHessianEqualTheClosedForms) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  ASSERT_TRUE(model.exact_derivatives) << model.derivatives_note;
  ElasticJointData data = MakeElasticJointData(model);
  TapedAcceleration taped(model.tree, model.K);
  TapeWork work;
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = RandomState(rng, 3.0);
    const Eigen::Vector2d mu(0.3, -0.7), u(0, 0);
    Eigen::VectorXd a, xdot(6);
    Eigen::MatrixXd A, H;
    taped.Jacobian(x.data(), a, A, work);
    Dynamics(model, data, x.data(), u.data(), xdot.data());  // MuJoCo's value
    EXPECT_LT((a - xdot.tail<2>()).norm(), 1e-11 * (1 + a.norm()));
    const Eigen::Matrix<double, 2, 6> jac = ClosedFormAccelerationJacobian(DoublePendulumParameters(), kCrossK, x);
    // round-off of |a| ~ 1e2 in doubles, as the dual numbers reach (ocp_elastic_dynamics_test)
    EXPECT_LT((A - jac).cwiseAbs().maxCoeff(), 1e-13 * (1 + jac.cwiseAbs().maxCoeff()));
    taped.Hessian(x.data(), mu.data(), H, work);
    const Eigen::Matrix<double, 6, 6> hess = ClosedFormAccelerationHessian(DoublePendulumParameters(), kCrossK, x, mu);
    // the reference differences complex-step Jacobians (error ~1e-9 of the scale); the finite
    // differences on MuJoCo reach 1e-5 (FiniteDifferenceHessianIsAccurate)
    EXPECT_LT((H - hess).cwiseAbs().maxCoeff(), 1e-7 * (1 + hess.cwiseAbs().maxCoeff()));
    EXPECT_EQ(H, H.transpose());
    EXPECT_EQ((H.topLeftCorner<2, 2>().cwiseAbs().maxCoeff()), 0.0);  // a is affine in θ
    EXPECT_LT((H.block<2, 2>(0, 4).cwiseAbs().maxCoeff()), 1e-14);  // M⁻¹K does not depend on q̇
  }
}

// the shoulder arm (3 joints, a cross-coupled K) and the Panda (7 joints, gravity, armature)
void CheckAgainstDifferences(const std::string& path, const char* site) {
  const ModelPtr m = LoadModel(path);
  const int n = m->nv;
  Eigen::MatrixXd K = ScaledInertia(m.get(), Eigen::VectorXd::Zero(n), 60);
  const ElasticJointModel model = MakeElasticJointModel(m.get(), K, site);
  ASSERT_TRUE(model.exact_derivatives) << model.derivatives_note;
  ElasticJointModel differences = model;
  differences.exact_derivatives = false;
  ElasticJointData data = MakeElasticJointData(model);
  TapedAcceleration taped(model.tree, model.K);
  TapeWork work;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x(3 * n), mu(n);
    for (int i = 0; i < x.size(); ++i) x[i] = uni(rng);
    for (int i = 0; i < n; ++i) mu[i] = uni(rng);
    Eigen::VectorXd a, a_fd;
    Eigen::MatrixXd A, A_fd, H, H_fd;
    taped.Jacobian(x.data(), a, A, work);
    AccelerationJacobian(differences, data, x.data(), a_fd, A_fd);
    EXPECT_LT((a - a_fd).norm(), 1e-11 * (1 + a.norm())) << path;  // MuJoCo's value
    // central differences with step 1e-6: truncation ~1e-12, round-off ~1e-10 of the scale
    EXPECT_LT((A - A_fd).cwiseAbs().maxCoeff(), 1e-7 * (1 + A.cwiseAbs().maxCoeff())) << path;
    taped.Hessian(x.data(), mu.data(), H, work);
    AccelerationHessian(differences, data, x.data(), mu.data(), H_fd);
    // second differences on MuJoCo: truncation ~step² and round-off ~1e-16/step², ~1e-5 relative
    EXPECT_LT((H - H_fd).cwiseAbs().maxCoeff(), 1e-4 * (1 + H.cwiseAbs().maxCoeff())) << path;
  }
}

TEST(TapedAcceleration, ShoulderAndPandaAgreeWithDifferencesOnMujoco) {
  CheckAgainstDifferences(ShoulderArmPath(), "ee");
  CheckAgainstDifferences(SourcePath("models/panda.xml"), "ee");
}

}  // namespace
}  // namespace xstiff::test
