// The Fig. 10 throw with torque-controlled motors (Eq. 8-9) solved end to end: the limit of a
// light, strong motor is the ideal motor θ̇ = u of Eq. (12); the solved trajectory keeps its
// bounds; a start is checked and given as solved like an ideal throw's.
#include "ocp/solve_throw.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "ocp/throw_transcription.h"
#include "ocp/trajectory_rollout.h"
#include "ocp_support.h"

namespace xstiff::test {
namespace {

// Fig. 10 coupled (K = 50·M(q0), hanging, T = 1 s, θ̇_max = 2 rad/s) on a coarser grid
ThrowProblem Fig10Coarse(int N) {
  static ModelPtr model = LoadModel(DoublePendulumPath());
  ThrowProblem p;
  p.model = model.get();
  p.q0 = Eigen::Vector2d::Zero();
  p.K = ScaledInertia(model.get(), p.q0, 50.0);
  p.T = 1.0;
  p.theta_dot_max = 2.0;
  p.N = N;
  p.seed = 1;
  p.multistart = 2;
  return p;
}

ThrowProblem WithMotors(ThrowProblem p, double B, double tau_max) {
  p.motor = MotorOcp{B * Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Constant(2, tau_max)};
  return p;
}

TEST(MotorThrow, ALightStrongMotorApproachesTheIdealMotor) {
  // B → 0 and tau_max → ∞ is the singular-perturbation limit θ̇ = u of Eq. (11)-(12): the motor
  // reaches any θ̇ within ±θ̇_max at once. Same grid, same starts.
  const ThrowProblem ideal = Fig10Coarse(30);
  const ThrowResult a = SolveThrow(ideal);
  ASSERT_TRUE(a.success()) << a.stats.status_name;
  const ThrowResult b = SolveThrow(WithMotors(ideal, 1e-3, 200));
  ASSERT_TRUE(b.success()) << b.stats.status_name;
  const ThrowResult c = SolveThrow(WithMotors(ideal, 1e-1, 10));
  ASSERT_TRUE(c.success()) << c.stats.status_name;
  // measured (N = 30, 2 starts): 8.0399 m/s ideal, 7.9841 light (gap 6.9e-3), 3.6117 heavy.
  // What is left is the transcription, not the motor: the ideal u is a quadratic bounded
  // everywhere, the motor's θ̇ a cubic state bounded everywhere through its Bernstein points
  // (motor_rate_shape.h), more conservative on a coarse grid: at N = 100 the gap is 1.9e-3
  // (8.0439 against 8.0591 m/s). 1.5e-2: twice the N = 30 gap, still 35 times below the heavy
  // motor's 0.55.
  const double gap = std::abs(b.stats.ee_speed - a.stats.ee_speed) / a.stats.ee_speed;
  EXPECT_LT(gap, 1.5e-2);
  // and a heavy, weak motor is measurably further from it: the limit is approached, not met by accident
  const double far = std::abs(c.stats.ee_speed - a.stats.ee_speed) / a.stats.ee_speed;
  EXPECT_GT(far, 5 * gap);
}

TEST(MotorThrow, SolvedTrajectoryKeepsItsBoundsAndItsDynamics) {
  const ThrowProblem p = WithMotors(Fig10Coarse(30), 0.1, 10);
  const ThrowResult r = SolveThrow(p);
  ASSERT_TRUE(r.success()) << r.stats.status_name;
  const Trajectory& traj = r.trajectory;
  ASSERT_EQ(traj.x.cols(), 8);
  EXPECT_LE(traj.u.cwiseAbs().maxCoeff(), 10 * (1 + 1e-7));        // τ, Ipopt's relaxed bound
  EXPECT_LE(traj.x.rightCols(2).cwiseAbs().maxCoeff(), 2 * (1 + 1e-7));  // θ̇ at the points
  // the collocation's cubic θ̇(t) keeps its bound between the points too (motor_rate_shape.h),
  // and τ(t) its own (control_shape.h); 1e-7: Ipopt's relaxed bounds
  const ElasticJointModel model = MakeElasticJointModel(p.model, p.K);
  ElasticJointData data = MakeElasticJointData(model);
  const MotorRow row = MakeMotorRow(p.motor->B, p.K);
  double rate_peak = 0, tau_peak = 0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * p.T / 3000;
    rate_peak = std::max(rate_peak, StateAt(model, data, traj, t, &row).tail(2).cwiseAbs().maxCoeff());
    tau_peak = std::max(tau_peak, ControlAt(traj, t).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(rate_peak, 2 * (1 + 1e-7));
  EXPECT_LE(tau_peak, 10 * (1 + 1e-7));
  EXPECT_GT(rate_peak, 2 * (1 - 1e-3));  // and the motor speed limit is reached
  // the collocated states follow Eq. (8)-(9): RK4 on the collocation's τ(t) ends where they do
  Eigen::VectorXd samples(1);
  samples << p.T;
  const Eigen::MatrixXd x_T = Rk4Rollout(model, data, traj.x.row(0).transpose(),
                                         [&traj](double t) { return ControlAt(traj, t); }, samples, 1e-4, &row);
  const Eigen::VectorXd collocated = traj.x.row(traj.x.rows() - 1).transpose();
  // [q, q̇] at T: measured 8.2e-4 (rad, rad/s) at N = 30, Hermite–Simpson's own error on the
  // 33 ms grid (the RK4 reference at 0.1 ms is ~1e-10); 3e-3 leaves margin for the optimum's moves
  EXPECT_LT((x_T.row(0).transpose() - collocated).segment(2, 4).cwiseAbs().maxCoeff(), 3e-3);
  // a solved start is recognised as this problem's, and not as the ideal problem's
  const StartSolution start = SolveThrowStart(p, 0);
  EXPECT_TRUE(StartMatchesProblem(p, start));
  EXPECT_FALSE(StartMatchesProblem(Fig10Coarse(30), start));
}

TEST(MotorThrow, ValidationNamesTheMotorData) {
  ThrowProblem p = WithMotors(Fig10Coarse(10), 0.1, 10);
  p.motor->tau_max[1] = 0;
  try {
    SolveThrow(p);
    FAIL() << "a zero torque limit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("torque limits"), std::string::npos) << e.what();
  }
  p = WithMotors(Fig10Coarse(10), -0.1, 10);
  EXPECT_THROW(SolveThrow(p), InputError);
}

}  // namespace
}  // namespace xstiff::test
