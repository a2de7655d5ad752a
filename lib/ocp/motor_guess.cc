// RK4 of Eq. (8)-(9) under a clipped motor velocity loop: the torque-controlled throw's random start.
#include "ocp/motor_guess.h"

#include <algorithm>

#include "common/errors.h"

namespace xstiff {

MotorGuess MotorRateLoopRollout(const ElasticJointModel& model, ElasticJointData& data, const MotorRow& row,
                                const Eigen::MatrixXd& B, const Eigen::VectorXd& tau_max, const Eigen::VectorXd& x0,
                                const ControlFunction& theta_dot_d, double t_c, const Eigen::VectorXd& samples,
                                double dt) {
  const int n = model.n, nx = 4 * n;
  XSTIFF_CHECK(x0.size() == nx && tau_max.size() == n && t_c > 0);
  // the loop's τ at state x and time t
  auto law = [&](const Eigen::VectorXd& x, double t) {
    const Eigen::VectorXd spring = model.K * (x.head(n) - x.segment(n, n));
    Eigen::VectorXd tau = spring + B * (theta_dot_d(t) - x.tail(n)) / t_c;
    for (int i = 0; i < n; ++i) tau[i] = std::clamp(tau[i], -tau_max[i], tau_max[i]);
    return tau;
  };
  auto f = [&](const Eigen::VectorXd& x, double t, Eigen::VectorXd& dx) {
    const Eigen::VectorXd tau = law(x, t);
    FullDynamics(model, data, row, x.data(), tau.data(), dx.data());
  };
  MotorGuess out;
  out.x.resize(samples.size(), nx);
  out.tau.resize(samples.size(), n);
  Eigen::VectorXd x = x0, k1(nx), k2(nx), k3(nx), k4(nx);
  double t = 0;
  for (int s = 0; s < samples.size(); ++s) {
    // to the sample time in steps of at most dt, the last one shortened (as Rk4Rollout)
    while (t < samples[s] - 1e-12) {
      const double step = std::min(dt, samples[s] - t);
      f(x, t, k1);
      f(x + 0.5 * step * k1, t + 0.5 * step, k2);
      f(x + 0.5 * step * k2, t + 0.5 * step, k3);
      f(x + step * k3, t + step, k4);
      x += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += step;
    }
    out.x.row(s) = x.transpose();
    out.tau.row(s) = law(x, samples[s]).transpose();
  }
  return out;
}

}  // namespace xstiff
