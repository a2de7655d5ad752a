// Eq. (12) on MuJoCo against closed forms, MuJoCo's own forward dynamics and its RK4 step.
#include "ocp/elastic_dynamics.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "ocp/trajectory_rollout.h"
#include "ocp_support.h"

namespace xstiff::test {
namespace {

using ElasticDynamicsTest = MujocoTest;

std::string Scientific(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2e", v);
  return buf;
}

const Eigen::Matrix2d kCrossK = (Eigen::Matrix2d() << 71.0, 22.0, 22.0, 9.0).finished();

TEST_F(ElasticDynamicsTest, MassMatrixAndBiasMatchClosedForm) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  ElasticJointData data = MakeElasticJointData(model);
  std::mt19937_64 rng(7);
  const DoublePendulumParameters p;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = RandomState(rng, 3.0);
    const Eigen::Vector2d q = x.segment<2>(2), qd = x.segment<2>(4);
    const Eigen::MatrixXd M = MassMatrix(model_.get(), data.d.get(), q);
    EXPECT_LT((M - ClosedFormM<double>(p, q[1])).norm(), 1e-12);
    SetConfiguration(model, data, q.data());
    AccelerationAtConfiguration(model, data, x.data(), qd.data());
    EXPECT_LT((data.h - ClosedFormH<double>(p, q, qd)).norm(), 1e-11);
  }
}

TEST_F(ElasticDynamicsTest, AccelerationMatchesMujocoForward) {
  // MuJoCo's full forward dynamics with the spring torque −K(q − θ) applied
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  ElasticJointData data = MakeElasticJointData(model);
  DataPtr d = MakeData(model_.get());
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = RandomState(rng, 3.0);
    const Eigen::Vector2d u(0.5, -1.0);
    Eigen::VectorXd xdot(6);
    Dynamics(model, data, x.data(), u.data(), xdot.data());
    mju_copy(d->qpos, x.data() + 2, 2);
    mju_copy(d->qvel, x.data() + 4, 2);
    Eigen::Map<Eigen::Vector2d>(d->qfrc_applied) = -kCrossK * (x.segment<2>(2) - x.segment<2>(0));
    mj_forward(model_.get(), d.get());
    EXPECT_LT((xdot.tail<2>() - Eigen::Map<Eigen::Vector2d>(d->qacc)).norm(),
              1e-10 * (1 + xdot.tail<2>().norm()));
    EXPECT_EQ(xdot.head<2>(), u);
    EXPECT_EQ(xdot.segment<2>(2), x.segment<2>(4));
  }
}

// the spring with θ(t) = θ0 + u·t, read by a process-wide passive callback in the test only
Eigen::Matrix2d g_K;
Eigen::Vector2d g_theta0, g_u;
void SpringCallback(const mjModel*, mjData* d) {
  const Eigen::Vector2d theta = g_theta0 + g_u * d->time;
  Eigen::Map<Eigen::Vector2d>(d->qfrc_passive) -=
      g_K * (Eigen::Map<Eigen::Vector2d>(d->qpos) - theta);
}

TEST_F(ElasticDynamicsTest, RolloutMatchesMujocoRk4Simulation) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  ElasticJointData data = MakeElasticJointData(model);
  std::mt19937_64 rng(3);
  Eigen::VectorXd x0 = RandomState(rng, 1.0);
  g_K = kCrossK;
  g_theta0 = x0.head<2>();
  g_u << 1.5, -2.0;

  // MuJoCo: 500 RK4 steps of 1 ms, the spring from mjcb_passive
  DataPtr d = MakeData(model_.get());
  mju_copy(d->qpos, x0.data() + 2, 2);
  mju_copy(d->qvel, x0.data() + 4, 2);
  mjfGeneric previous = mjcb_passive;  // the core dispatcher, if installed
  mjcb_passive = SpringCallback;
  for (int step = 0; step < 500; ++step) mj_step(model_.get(), d.get());
  mjcb_passive = previous;
  ASSERT_NEAR(d->time, 0.5, 1e-12);

  // ours: RK4 on Eq. (12) with the same step, θ integrated from u
  Eigen::VectorXd samples(1);
  samples << 0.5;
  const Eigen::MatrixXd x = Rk4Rollout(
      model, data, x0, [](double) { return Eigen::Vector2d(g_u); }, samples, 1e-3);
  EXPECT_LT((x.row(0).segment<2>(0).transpose() - (g_theta0 + 0.5 * g_u)).norm(), 1e-12);
  EXPECT_LT((x.row(0).segment<2>(2).transpose() - Eigen::Map<Eigen::Vector2d>(d->qpos)).norm(), 1e-6);
  EXPECT_LT((x.row(0).segment<2>(4).transpose() - Eigen::Map<Eigen::Vector2d>(d->qvel)).norm(), 1e-5);
}

// worst relative error of ∂a/∂x against complex-step derivatives of the closed form (exact
// to round-off) over 50 seeded states
double WorstJacobianError(const ElasticJointModel& model) {
  ElasticJointData data = MakeElasticJointData(model);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd x(6);
    for (int i = 0; i < 6; ++i) x[i] = uni(rng);
    Eigen::VectorXd a;
    Eigen::MatrixXd A;
    AccelerationJacobian(model, data, x.data(), a, A);
    const Eigen::Matrix<double, 2, 6> ref = ClosedFormAccelerationJacobian(DoublePendulumParameters(), kCrossK, x);
    worst = std::max(worst, (A - ref).cwiseAbs().maxCoeff() / (1 + ref.cwiseAbs().maxCoeff()));
  }
  return worst;
}

TEST_F(ElasticDynamicsTest, ExactJacobianEqualsTheClosedFormsToRoundOff) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  ASSERT_TRUE(model.exact_derivatives) << model.derivatives_note;
  const double worst = WorstJacobianError(model);
  RecordProperty("worst_relative_error", Scientific(worst));
  EXPECT_LT(worst, 1e-13);  // round-off of |a| ~ 1e2 in doubles; differences reach ~1e-9 at best
}

TEST_F(ElasticDynamicsTest, FiniteDifferenceJacobianIsAccurate) {
  // against complex-step derivatives of the closed form (exact to round-off)
  ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  model.exact_derivatives = false;
  RecordProperty("worst_relative_error", Scientific(WorstJacobianError(model)));
  EXPECT_LT(WorstJacobianError(model), 1e-8);
}

// worst relative error of ∇²(μᵀa) against the closed form's (differences of its complex-step
// Jacobian) over 20 seeded states
double WorstHessianError(const ElasticJointModel& model) {
  ElasticJointData data = MakeElasticJointData(model);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x(6);
    for (int i = 0; i < 6; ++i) x[i] = uni(rng);
    const Eigen::Vector2d mu(0.3, -0.7);
    Eigen::MatrixXd H;
    AccelerationHessian(model, data, x.data(), mu.data(), H);
    const Eigen::Matrix<double, 6, 6> ref =
        ClosedFormAccelerationHessian(DoublePendulumParameters(), kCrossK, x, mu);
    // the θθ and θq̇ blocks are exactly zero in the reference too
    EXPECT_LT((ref.topLeftCorner<2, 2>().cwiseAbs().maxCoeff()), 1e-6);
    EXPECT_LT((ref.block<2, 2>(0, 4).cwiseAbs().maxCoeff()), 1e-6);
    worst = std::max(worst, (H - ref).cwiseAbs().maxCoeff() / (1 + ref.cwiseAbs().maxCoeff()));
  }
  return worst;
}

TEST_F(ElasticDynamicsTest, FiniteDifferenceHessianIsAccurate) {
  ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  model.exact_derivatives = false;  // the taped Hessian: taped_acceleration_test.cc
  const double worst = WorstHessianError(model);
  RecordProperty("worst_relative_error", Scientific(worst));
  EXPECT_LT(worst, 1e-5);
}

TEST_F(ElasticDynamicsTest, BalancedThetaHoldsTheArmAtRest) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), kCrossK);
  ElasticJointData data = MakeElasticJointData(model);
  const Eigen::Vector2d q0(0.8, -0.4);
  const Eigen::VectorXd theta0 = BalancedTheta(model, data, q0);
  Eigen::VectorXd x(6), xdot(6);
  x << theta0, q0, Eigen::Vector2d::Zero();
  Dynamics(model, data, x.data(), Eigen::Vector2d::Zero().eval().data(), xdot.data());
  EXPECT_LT(xdot.norm(), 1e-12);
}

TEST_F(ElasticDynamicsTest, BadInputThrowsWithHowToFix) {
  EXPECT_THROW(MakeElasticJointModel(model_.get(), Eigen::Matrix3d::Identity()),
               InputError);
  EXPECT_THROW(MakeElasticJointModel(model_.get(), kCrossK, "no_such_site"),
               InputError);
}

}  // namespace
}  // namespace xstiff::test
