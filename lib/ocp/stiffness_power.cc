#include "ocp/stiffness_power.h"

#include "common/errors.h"

namespace xstiff {

double StiffnessPower(const VsaOcp& vsa, const Eigen::VectorXd& theta, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& w) {
  const Eigen::VectorXd delta = theta - q;
  return 0.5 * delta.dot(vsa.K(w.data()) * delta);  // K is linear in s: K̇ = K(w)
}

double MotorSpringPower(const Eigen::MatrixXd& K, const Eigen::VectorXd& theta, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& theta_dot) {
  return theta_dot.dot(K * (theta - q));
}

StiffnessWork StiffnessWorkOf(const VsaOcp& vsa, const Trajectory& traj) {
  const int ns = vsa.ns();
  const int n = static_cast<int>(traj.u.cols()) - ns;
  const int points = static_cast<int>(traj.time.size());
  XSTIFF_CHECK(n > 0 && traj.x.cols() == 3 * n + ns && points % 2 == 1);
  StiffnessWork out;
  out.p_stiffness.resize(points);
  out.p_motor.resize(points);
  for (int j = 0; j < points; ++j) {
    const Eigen::VectorXd x = traj.x.row(j).transpose(), u = traj.u.row(j).transpose();
    const Eigen::VectorXd theta = x.head(n), q = x.segment(n, n);
    out.p_stiffness[j] = StiffnessPower(vsa, theta, q, u.tail(ns));
    out.p_motor[j] = MotorSpringPower(vsa.K(x.data() + 3 * n), theta, q, u.head(n));
  }
  for (int a = 0; a + 2 < points; a += 2) {
    const double h = traj.time[a + 2] - traj.time[a];
    auto simpson = [&](const Eigen::VectorXd& p) { return h / 6 * (p[a] + 4 * p[a + 1] + p[a + 2]); };
    out.W_stiffness += simpson(out.p_stiffness);
    out.W_motor += simpson(out.p_motor);
  }
  return out;
}

std::map<std::string, double> VsaThrowMetrics(const VsaOcp& vsa, const Trajectory& traj) {
  const StiffnessWork work = StiffnessWorkOf(vsa, traj);
  const Eigen::MatrixXd s = traj.x.rightCols(vsa.ns());
  // the stiffness's switching, counted as control_switches counts u's (throw_metrics.h): sign
  // changes of w = ṡ on the grid outside |w| < w_max/2, summed over the s_j
  const Eigen::MatrixXd w = traj.u.rightCols(vsa.ns());
  int switches = 0;
  for (int j = 0; j < vsa.ns(); ++j) {
    int sign = 0;
    for (int k = 0; k < w.rows(); ++k) {
      if (!(std::abs(w(k, j)) >= 0.5 * vsa.w_max) || vsa.w_max <= 0) continue;
      const int now = w(k, j) > 0 ? 1 : -1;
      switches += sign != 0 && now != sign ? 1 : 0;
      sign = now;
    }
  }
  return {{"vsa_stiffness_work", work.W_stiffness},
          {"vsa_switches", static_cast<double>(switches)},
          {"vsa_motor_work", work.W_motor},
          {"vsa_s_min", s.minCoeff()},
          {"vsa_s_max", s.maxCoeff()},
          {"vsa_s_final", s.row(s.rows() - 1).mean()}};
}

}  // namespace xstiff
