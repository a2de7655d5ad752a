#include "ocp/loop_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "common/errors.h"
#include "ocp/trajectory_rollout.h"
#include "scenario/scenario_model.h"

namespace xstiff {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double RmsOf(const Eigen::VectorXd& v) { return v.size() ? std::sqrt(v.squaredNorm() / v.size()) : 0; }

// the order of the peak times (indices sorted by time; ties by index)
std::vector<int> Order(const std::vector<double>& times) {
  std::vector<int> order(times.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return times[a] < times[b]; });
  return order;
}

// the smallest kp from which on (every larger kp of the sweep too) `holds` is true; NaN if none
template <class F>
double SmallestKpFromWhichOn(const std::vector<LoopSweepPoint>& points, F holds) {
  std::vector<const LoopSweepPoint*> sorted;
  for (const LoopSweepPoint& p : points) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->kp < b->kp; });
  double from = kNaN;
  for (auto it = sorted.rbegin(); it != sorted.rend(); ++it) {
    if (!holds(**it)) break;
    from = (*it)->kp;
  }
  return from;
}

}  // namespace

std::vector<double> LinkSpeedPeakTimes(const mjModel* m, const std::vector<ScalarJoint>& joints, const Recording& rec) {
  const DataPtr data = MakeData(m);
  mjData* d = data.get();
  const int n = static_cast<int>(joints.size());
  std::vector<int> q_col(n), qd_col(n);
  for (int i = 0; i < n; ++i) {
    q_col[i] = rec.Find("q:" + joints[i].name);
    qd_col[i] = rec.Find("qd:" + joints[i].name);
    XSTIFF_CHECK(q_col[i] >= 0 && qd_col[i] >= 0);
  }
  const int time_col = rec.Find("time");
  std::vector<double> peak(n, -1), when(n, 0);
  for (size_t r = 0; r < rec.rows(); ++r) {
    for (int i = 0; i < n; ++i) {
      d->qpos[joints[i].qpos_adr] = rec.at(r, q_col[i]);
      d->qvel[joints[i].dof_adr] = rec.at(r, qd_col[i]);
    }
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    for (int i = 0; i < n; ++i) {
      const int body = m->jnt_bodyid[joints[i].id];
      const double speed = mju_norm3(d->cvel + 6 * body);  // cvel = [ω, v]: ω is frame independent
      if (speed > peak[i]) {
        peak[i] = speed;
        when[i] = rec.at(r, time_col);
      }
    }
  }
  return when;
}

LoopSweep IdealReference(const Scenario& s, const ElasticJointModel& ocp_model, const ReplayOutcome& ideal) {
  const mjModel* m = PreparedModelOf(s)->get();
  const std::vector<ScalarJoint> joints = ScalarJoints(m);
  const int n = static_cast<int>(joints.size());
  ElasticJointData data = MakeElasticJointData(ocp_model);
  LoopSweep reference;
  reference.ideal_speed = EeVelocity(ocp_model, data, ideal.x_final.data() + n, ideal.x_final.data() + 2 * n).norm();
  reference.ideal_peak_times = LinkSpeedPeakTimes(m, joints, ideal.recording);
  return reference;
}

LoopSweepPoint MeasureLoopReplay(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                                 const LoopSweep& reference, double kp, double timestep, const ReplayOutcome& r) {
  const mjModel* m = PreparedModelOf(s)->get();
  const std::vector<ScalarJoint> joints = ScalarJoints(m);
  const int n = static_cast<int>(joints.size());
  ElasticJointData ocp_data = MakeElasticJointData(ocp_model);
  LoopSweepPoint p;
  p.kp = kp;
  p.timestep = timestep;
  p.diverged = r.diverged;
  p.ee_speed = EeVelocity(ocp_model, ocp_data, r.x_final.data() + n, r.x_final.data() + 2 * n).norm();
  p.speed_error = std::abs(p.ee_speed - reference.ideal_speed) / std::max(reference.ideal_speed, 1e-12);
  const std::vector<double> peaks = LinkSpeedPeakTimes(m, joints, r.recording);
  p.peak_order_same = Order(peaks) == Order(reference.ideal_peak_times);
  p.proximo_distal = std::is_sorted(peaks.begin(), peaks.end()) &&
                     std::adjacent_find(peaks.begin(), peaks.end()) == peaks.end();
  for (int i = 0; i < n; ++i) {
    p.peak_shift_max = std::max(p.peak_shift_max, std::abs(peaks[i] - reference.ideal_peak_times[i]));
  }
  const Recording& rec = r.recording;
  const Eigen::VectorXd time = rec.Column("time");
  const double T = traj.time[traj.time.size() - 1];
  Eigen::VectorXd tracking(time.size() * n);
  // the ideal motor's θ at each sample: θ0 + ∫u, exact for the collocation's piecewise quadratic
  Eigen::MatrixXd theta_ideal(time.size(), n);
  for (int k = 0; k < time.size(); ++k) {
    theta_ideal.row(k) = traj.x.row(0).head(n) + ControlIntegral(traj, 0, std::min(time[k], T)).transpose();
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd theta = rec.Column("theta:" + joints[i].name);
    const Eigen::VectorXd rate = rec.Column("thetad:" + joints[i].name);
    const Eigen::VectorXd u = rec.Column("u:" + joints[i].name);
    const Eigen::VectorXd tau = rec.Column("tau:" + joints[i].name);
    for (int k = 0; k < time.size(); ++k) {
      p.theta_lag_max = std::max(p.theta_lag_max, std::abs(theta[k] - theta_ideal(k, i)));
      tracking[i * time.size() + k] = rate[k] - u[k];
    }
    p.tau_peak = std::max(p.tau_peak, tau.cwiseAbs().maxCoeff());
  }
  p.tracking_rms = RmsOf(tracking);
  return p;
}

LoopSweep RunLoopSweep(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                       const ReplayOutcome& ideal, const std::vector<double>& kp_values) {
  XSTIFF_CHECK(s.motor_side());
  const int n = ocp_model.n;
  LoopSweep sweep = IdealReference(s, ocp_model, ideal);
  for (double kp : kp_values) {
    const int substeps = LoopSubsteps(s, kp);
    const LoopMotors motors{s.motors->inertia, Eigen::VectorXd::Constant(n, kp)};
    const ReplayOutcome r = ReplayThrowThroughLoop(s, ocp_model, traj, motors, substeps);
    sweep.points.push_back(MeasureLoopReplay(s, ocp_model, traj, sweep, kp, s.timestep / substeps, r));
  }
  return sweep;
}

Recording LoopSweepTable(const LoopSweep& sweep) {
  Recording table({"kp", "epsilon", "timestep", "ee_speed", "ee_speed_ideal", "speed_error", "peak_order_same",
                   "proximo_distal", "peak_shift_max", "theta_lag_max", "tracking_rms", "tau_peak", "diverged"});
  for (const LoopSweepPoint& p : sweep.points) {
    const double row[] = {p.kp,           1 / p.kp,
                          p.timestep,     p.ee_speed,
                          sweep.ideal_speed, p.speed_error,
                          p.peak_order_same ? 1.0 : 0.0, p.proximo_distal ? 1.0 : 0.0,
                          p.peak_shift_max, p.theta_lag_max,
                          p.tracking_rms, p.tau_peak,
                          p.diverged ? 1.0 : 0.0};
    table.Append(row);
  }
  return table;
}

std::map<std::string, double> LoopSweepMetrics(const LoopSweep& sweep) {
  std::map<std::string, double> v;
  // the slope of log(speed error) over log ε on the three largest K_P (the asymptotic end),
  // least squares; undecidable (NaN) with fewer than two usable points
  std::vector<const LoopSweepPoint*> sorted;
  for (const LoopSweepPoint& p : sweep.points) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->kp > b->kp; });
  std::vector<double> x, y;
  for (const LoopSweepPoint* p : sorted) {
    if (x.size() == 3) break;
    if (p->diverged || !(p->speed_error > 0)) continue;
    x.push_back(std::log(1 / p->kp));
    y.push_back(std::log(p->speed_error));
  }
  double rate = kNaN;
  if (x.size() >= 2) {
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    const double my = std::accumulate(y.begin(), y.end(), 0.0) / y.size();
    double sxy = 0, sxx = 0;
    for (size_t k = 0; k < x.size(); ++k) {
      sxy += (x[k] - mx) * (y[k] - my);
      sxx += (x[k] - mx) * (x[k] - mx);
    }
    rate = sxy / sxx;
  }
  v["loop_convergence_rate"] = rate;
  // 1 %: a tenth of the coupled/uncoupled speed gap of Figs. 10 and 12 (8.06 vs 8.98 m/s and
  // 8.8 vs 11.1 m/s), so a comparison between the designs survives an error below it
  v["loop_kp_speed_1pct"] = SmallestKpFromWhichOn(sweep.points, [](const LoopSweepPoint& p) {
    return !p.diverged && p.speed_error <= 0.01;
  });
  // the torque that 1 % costs: the peak at that smallest K_P (NaN when no K_P of the sweep reaches it)
  v["loop_tau_peak_1pct"] = kNaN;
  for (const LoopSweepPoint& p : sweep.points) {
    if (p.kp == v["loop_kp_speed_1pct"]) v["loop_tau_peak_1pct"] = p.tau_peak;
  }
  v["loop_kp_sequence"] = SmallestKpFromWhichOn(sweep.points, [](const LoopSweepPoint& p) {
    return !p.diverged && p.peak_order_same;
  });
  if (!sorted.empty()) {
    v["loop_tau_peak_max_kp"] = sorted.front()->tau_peak;
    v["loop_speed_error_max_kp"] = sorted.front()->speed_error;
  }
  return v;
}

}  // namespace xstiff
