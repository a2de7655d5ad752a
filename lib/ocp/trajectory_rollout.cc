// Interpolants of a Hermite–Simpson trajectory and RK4 of Eq. (12) along a control.
#include "ocp/trajectory_rollout.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "ocp/vsa_dynamics.h"

namespace xstiff {
namespace {

// the interval holding t and the position s = τ/h ∈ [0, 1] inside it
struct IntervalPoint {
  int k = 0;
  double h = 0;
  double s = 0;
};

IntervalPoint Locate(const Trajectory& traj, double t) {
  const int points = static_cast<int>(traj.time.size());
  XSTIFF_CHECK(points >= 3 && points % 2 == 1);
  const int N = (points - 1) / 2;
  const double T = traj.time[points - 1];
  IntervalPoint p;
  p.h = T / N;
  t = std::clamp(t, 0.0, T);
  p.k = std::min(static_cast<int>(t / p.h), N - 1);
  p.s = (t - p.k * p.h) / p.h;
  return p;
}

// ∫_0^{s·h} of the quadratic through (0, u_a), (h/2, u_m), (h, u_b) on interval k
Eigen::VectorXd QuadraticIntegral(const Trajectory& traj, int k, double h, double s) {
  // antiderivatives of the Lagrange weights 2(s − ½)(s − 1), −4s(s − 1), 2s(s − ½)
  const double s2 = s * s, s3 = s2 * s;
  const double ia = 2 * s3 / 3 - 1.5 * s2 + s;
  const double im = -4 * s3 / 3 + 2 * s2;
  const double ib = 2 * s3 / 3 - 0.5 * s2;
  return h * (ia * traj.u.row(2 * k).transpose() + im * traj.u.row(2 * k + 1).transpose() +
              ib * traj.u.row(2 * k + 2).transpose());
}

// ∫_0^t u
Eigen::VectorXd ControlIntegralFromZero(const Trajectory& traj, double t) {
  const IntervalPoint p = Locate(traj, t);
  Eigen::VectorXd sum = QuadraticIntegral(traj, p.k, p.h, p.s);
  for (int k = 0; k < p.k; ++k) sum += QuadraticIntegral(traj, k, p.h, 1.0);
  return sum;
}

}  // namespace

Eigen::VectorXd ControlAt(const Trajectory& traj, double t) {
  const IntervalPoint p = Locate(traj, t);
  const double s = p.s;
  const double la = 2 * (s - 0.5) * (s - 1), lm = -4 * s * (s - 1), lb = 2 * s * (s - 0.5);
  return la * traj.u.row(2 * p.k).transpose() + lm * traj.u.row(2 * p.k + 1).transpose() +
         lb * traj.u.row(2 * p.k + 2).transpose();
}

Eigen::VectorXd ControlIntegral(const Trajectory& traj, double t0, double t1) {
  XSTIFF_CHECK(t0 <= t1);
  const IntervalPoint a = Locate(traj, t0), b = Locate(traj, t1);
  if (a.k == b.k) return QuadraticIntegral(traj, b.k, b.h, b.s) - QuadraticIntegral(traj, a.k, a.h, a.s);
  return ControlIntegralFromZero(traj, t1) - ControlIntegralFromZero(traj, t0);
}

Eigen::VectorXd StateAt(const ElasticJointModel& model, ElasticJointData& data,
                        const Trajectory& traj, double t, const MotorRow* motor, const VsaOcp* vsa) {
  const int nx = (motor ? 4 : 3) * model.n + (vsa ? vsa->ns() : 0);
  XSTIFF_CHECK(traj.x.cols() == nx);
  const IntervalPoint p = Locate(traj, t);
  Eigen::VectorXd f[3];
  for (int i = 0; i < 3; ++i) {
    const int j = 2 * p.k + i;
    const Eigen::VectorXd x = traj.x.row(j).transpose(), u = traj.u.row(j).transpose();
    f[i].resize(nx);
    if (motor) {
      FullDynamics(model, data, *motor, x.data(), u.data(), f[i].data());
    } else if (vsa) {
      VsaDynamics(model, data, *vsa, x.data(), u.data(), f[i].data());
    } else {
      Dynamics(model, data, x.data(), u.data(), f[i].data());
    }
  }
  const double tau = p.s * p.h;
  return traj.x.row(2 * p.k).transpose() + f[0] * tau +
         0.5 * (-3 * f[0] + 4 * f[1] - f[2]) * tau * p.s +
         (2 * f[0] - 4 * f[1] + 2 * f[2]) * tau * p.s * p.s / 3;
}

Eigen::MatrixXd Rk4Rollout(const ElasticJointModel& model, ElasticJointData& data,
                           const Eigen::VectorXd& x0, const ControlFunction& u,
                           const Eigen::VectorXd& samples, double dt, const MotorRow* motor) {
  const int nx = (motor ? 4 : 3) * model.n;
  XSTIFF_CHECK(x0.size() == nx);
  Eigen::MatrixXd out(samples.size(), nx);
  Eigen::VectorXd x = x0, k1(nx), k2(nx), k3(nx), k4(nx), xs(nx);
  double t = 0;
  auto f = [&](const Eigen::VectorXd& xx, double tt, Eigen::VectorXd& dx) {
    const Eigen::VectorXd uu = u(tt);
    if (motor) {
      FullDynamics(model, data, *motor, xx.data(), uu.data(), dx.data());
    } else {
      Dynamics(model, data, xx.data(), uu.data(), dx.data());
    }
  };
  for (int s = 0; s < samples.size(); ++s) {
    // integrate to the sample time with steps of at most dt, the last one shortened
    while (t < samples[s] - 1e-12) {
      const double step = std::min(dt, samples[s] - t);
      f(x, t, k1);
      xs = x + 0.5 * step * k1;
      f(xs, t + 0.5 * step, k2);
      xs = x + 0.5 * step * k2;
      f(xs, t + 0.5 * step, k3);
      xs = x + step * k3;
      f(xs, t + step, k4);
      x += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += step;
    }
    out.row(s) = x.transpose();
  }
  return out;
}

Eigen::VectorXd ReplayFinalState(const ElasticJointModel& model, ElasticJointData& data,
                                 const Trajectory& traj, double dt) {
  Eigen::VectorXd samples(1);
  samples << traj.time[traj.time.size() - 1];
  const Eigen::MatrixXd x = Rk4Rollout(
      model, data, traj.x.row(0).transpose(),
      [&traj](double t) { return ControlAt(traj, t); }, samples, dt);
  return x.row(0).transpose();
}

}  // namespace xstiff
