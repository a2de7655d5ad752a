// Solver, speed, bang-bang, sequence and energy readings of a solved and replayed throw.
#include "ocp/throw_metrics.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "record/constraint_activity.h"
#include "ocp/throw_analysis.h"

namespace xstiff {
namespace {

constexpr double kAtBoundTolerance = 1e-3;  // rad/s: Ipopt's interior point stops just inside
constexpr double kLastQuarter = 0.75;       // of T

// θ̇_max Σ_i ‖J_i(q0)‖: the end-effector speed bound of a rigid arm (q̇ = θ̇) at q0
double RigidArmBound(const ThrowProblem& p, const ElasticJointModel& model, ElasticJointData& data) {
  SetConfiguration(model, data, p.q0.data());
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> J(3, model.n);
  mj_jacSite(model.m, data.d.get(), J.data(), nullptr, model.site);
  double sum = 0;
  for (int i = 0; i < model.n; ++i) sum += J.col(i).norm();
  return p.theta_dot_max * sum;
}

}  // namespace

std::map<std::string, double> ComputeThrowMetrics(const ThrowProblem& p, const ThrowResult& result,
                                                  const ElasticJointModel& model, const ReplayOutcome& replay,
                                                  const std::vector<std::string>& joints) {
  const int n = model.n;
  XSTIFF_CHECK(static_cast<int>(joints.size()) == n);
  ElasticJointData data = MakeElasticJointData(model);
  const Trajectory& traj = result.trajectory;
  std::map<std::string, double> v;

  // solver
  v["ipopt_status"] = result.stats.status;
  v["ipopt_iterations"] = result.stats.iterations;
  v["objective"] = result.stats.objective;
  v["constraint_violation"] = result.stats.constraint_violation;
  int successes = 0;
  for (const SolveStats& s : result.starts) successes += s.success ? 1 : 0;
  v["multistart_successes"] = successes;
  // how sure the kept optimum is: the slowest successful start, the spread (v_max − v_min)/v_max,
  // and how many starts reached the kept objective (within 1e-4 relative; a unique best of
  // many starts is the least certain optimum: issue 30's multistart spread)
  // (the best start's objective, not result.stats': optimal_control.refine solves that again)
  double v_min = INFINITY, v_max = -INFINITY, best = INFINITY;
  for (const SolveStats& s : result.starts) {
    if (s.success) best = std::min(best, s.objective);
  }
  int at_best = 0;
  for (const SolveStats& s : result.starts) {
    if (!s.success) continue;
    v_min = std::min(v_min, s.ee_speed), v_max = std::max(v_max, s.ee_speed);
    at_best += std::abs(s.objective - best) <= 1e-4 * std::max(std::abs(best), 1e-12) ? 1 : 0;
  }
  if (successes > 0) {
    v["multistart_speed_min"] = v_min;
    v["multistart_speed_spread"] = v_max > 0 ? (v_max - v_min) / v_max : 0;
    v["multistart_at_best"] = at_best;
  }
  v["exact_derivatives"] = result.exact_derivatives ? 1 : 0;

  // speed: collocation against the MuJoCo replay
  const double speed = result.stats.ee_speed;
  const Eigen::VectorXd& xr = replay.x_final;
  const double speed_replay = EeVelocity(model, data, xr.data() + n, xr.data() + 2 * n).norm();
  const Eigen::VectorXd x_T = traj.x.row(traj.x.rows() - 1).transpose();
  v["ee_speed_final"] = speed;
  v["ee_speed_replay"] = speed_replay;
  v["replay_speed_error"] = std::abs(speed_replay - speed) / std::max(speed, 1e-12);
  // [q, q̇]: columns n … 3n (with torque-controlled motors θ̇ follows them)
  v["replay_state_error"] = (xr.segment(n, 2 * n) - x_T.segment(n, 2 * n)).cwiseAbs().maxCoeff();
  double q_error = 0;
  const Recording& rec = replay.recording;
  for (const std::string& j : joints) {
    q_error = std::max(q_error, (rec.Column("q:" + j) - rec.Column("ocp:q:" + j)).cwiseAbs().maxCoeff());
  }
  v["replay_q_error_max"] = q_error;
  // steps of the replay in which a joint limit or a contact acted: the grid points are kept in
  // the model's ranges, the motion between them is not; 0 says it stayed inside at every step
  long hit_steps = 0;
  for (const ConstraintActivity& a : replay.constraints) hit_steps += IsHit(a) ? a.steps : 0;
  v["replay_constraint_steps"] = static_cast<double>(hit_steps);
  const double rigid = RigidArmBound(p, model, data);
  v["ee_speed_rigid_bound"] = rigid;
  v["ee_speed_ratio"] = speed / rigid;

  // bang-bang
  // the control is θ̇ within ±θ̇_max, or with torque-controlled motors τ_i within ±tau_max_i:
  // read as τ_i/tau_max_i within ±1 (the tolerance then 1e-3 of the limit)
  Trajectory control = traj;
  control.u = traj.u.leftCols(n);  // θ̇ or τ (a variable stiffness's w follows)
  double bound = p.theta_dot_max;
  if (p.motor) {
    control.u = traj.u.leftCols(n) * p.motor->tau_max.cwiseInverse().asDiagonal();
    bound = 1;
  }
  const Eigen::VectorXd at_bound = FractionAtBound(control, bound, kAtBoundTolerance);
  const Eigen::VectorXi switches = SignChanges(control.u, 0.5 * bound);
  for (int i = 0; i < n; ++i) {
    v["u_at_bound:" + joints[i]] = at_bound[i];
    v["u_switches:" + joints[i]] = switches[i];
  }
  v["control_at_bound_fraction"] = at_bound.mean();
  v["control_switches"] = switches.sum();

  // proximo-distal sequence
  const VelocityPeaks peaks = FindVelocityPeaks(model, data, traj);
  for (int i = 0; i < n; ++i) {
    v["qd_peak_time:" + joints[i]] = peaks.joint_time[i];
    v["link_speed_peak_time:" + joints[i]] = peaks.link_time[i];
  }
  v["proximo_distal"] = peaks.proximo_distal ? 1 : 0;

  // energy at and near T, from the replay's samples
  if (rec.rows() > 0) {
    const size_t last = rec.rows() - 1;
    const double kinetic = rec.at(last, rec.Find("E:kin")), spring = rec.at(last, rec.Find("E:spring"));
    v["kinetic_fraction_final"] = kinetic / std::max(kinetic + spring, 1e-12);
    const Eigen::VectorXd time = rec.Column("time");
    const double T = traj.time[traj.time.size() - 1];
    for (const std::string& j : joints) {
      const Eigen::VectorXd e = rec.Column("E_cross:" + j).cwiseAbs();
      double late = 0, late_sum = 0;
      int late_count = 0;
      for (int k = 0; k < e.size(); ++k) {
        if (time[k] < kLastQuarter * T - 1e-12) continue;
        late = std::max(late, e[k]);
        late_sum += e[k];
        ++late_count;
      }
      const double peak = e.maxCoeff();
      v["e_cross_last_quarter:" + j] = late;
      v["e_cross_last_quarter_mean:" + j] = late_count > 0 ? late_sum / late_count : 0.0;
      v["e_cross_last_quarter_ratio:" + j] = peak > 0 ? late / peak : 0.0;
    }
  }
  return v;
}

std::map<std::string, std::string> StructurallyZeroThrowMetrics(const Eigen::MatrixXd& K,
                                                                const std::vector<std::string>& joints) {
  std::map<std::string, std::string> out;
  for (int i = 0; i < K.rows() && i < static_cast<int>(joints.size()); ++i) {
    bool coupled = false;
    for (int j = 0; j < K.cols(); ++j) coupled |= j != i && K(i, j) != 0;
    if (coupled) continue;
    const std::string why = "zero by construction: K has no coupling into " + joints[i] + " (K_ij = 0 for j != i)";
    for (const char* prefix : {"e_cross_last_quarter:", "e_cross_last_quarter_mean:", "e_cross_last_quarter_ratio:"}) {
      out[prefix + joints[i]] = why;
    }
  }
  return out;
}

}  // namespace xstiff
