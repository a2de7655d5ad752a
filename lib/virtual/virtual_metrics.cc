#include "virtual/virtual_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "metrics/directedness.h"
#include "metrics/ellipse_fit.h"
#include "metrics/orbit_closure.h"
#include "metrics/single_frequency.h"

namespace xstiff {
namespace {

// deg between a and b; NaN if either is zero
double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double n = a.norm() * b.norm();
  if (!(n > 0)) return std::numeric_limits<double>::quiet_NaN();
  return std::acos(std::clamp(a.dot(b) / n, -1.0, 1.0)) * 180 / M_PI;
}

// the recorded end-effector position at the first sample at or after t
Eigen::Vector3d EeAt(const Recording& rec, const Eigen::VectorXd& time, double t) {
  Eigen::Index k = 0;
  while (k + 1 < time.size() && time[k] < t - 1e-12) ++k;
  return Eigen::Vector3d(rec.at(k, rec.Find("ee:x")), rec.at(k, rec.Find("ee:y")), rec.at(k, rec.Find("ee:z")));
}

// The slingshot of §3.1: where the end effector goes in the first quarter period after the
// release, against the draw direction, the displacement drawn and the hand's force (header).
void AddSlingshotMetrics(const Recording& rec, const VirtualRunFacts& f, double period,
                         std::map<std::string, double>& out) {
  const Eigen::VectorXd time = rec.Column("time");
  if (time.size() == 0 || f.draw_release + period / 4 > time[time.size() - 1]) return;  // ends too soon
  const Eigen::Vector3d drawn = EeAt(rec, time, f.draw_release) - EeAt(rec, time, f.draw_begin);
  const Eigen::Vector3d back = EeAt(rec, time, f.draw_release + period / 4) - EeAt(rec, time, f.draw_release);
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  long samples = 0;
  for (Eigen::Index k = 0; k < time.size(); ++k) {
    if (time[k] < f.hold_begin_line || time[k] > f.draw_release) continue;
    force += Eigen::Vector3d(rec.at(k, rec.Find("f_ext:x")), rec.at(k, rec.Find("f_ext:y")), rec.at(k, rec.Find("f_ext:z")));
    ++samples;
  }
  out["release_angle_to_draw"] = AngleDeg(back, -*f.draw_direction);
  out["release_angle_to_displacement"] = AngleDeg(back, -drawn);
  if (samples > 0) out["release_angle_to_force"] = AngleDeg(back, -force / static_cast<double>(samples));
  out["draw_displacement"] = drawn.norm();
}


// Rows [first, last) of the samples with t0 ≤ t < t1.
std::pair<Eigen::Index, Eigen::Index> Window(const Eigen::VectorXd& time, double t0, double t1) {
  Eigen::Index first = 0, last = time.size();
  while (first < last && time[first] < t0 - 1e-9) ++first;
  while (last > first && time[last - 1] >= t1 - 1e-9) --last;
  return {first, last};
}

// Mean over rows of the distal joint's share of the per-joint energies.
double DistalShare(const Recording& rec, const VirtualRunFacts& f, Eigen::Index first, Eigen::Index last) {
  double distal = 0, total = 0;
  const int n = static_cast<int>(f.active.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd q = rec.Column("q:" + f.active[i]).segment(first, last - first);
    const Eigen::VectorXd qd = rec.Column("qd:" + f.active[i]).segment(first, last - first);
    const double e = 0.5 * f.M_diag[i] * qd.squaredNorm() + 0.5 * f.K_diag[i] * (q.array() - f.q_hat0[i]).square().sum();
    total += e;
    if (i == n - 1) distal = e;
  }
  return total > 0 ? distal / total : 0;
}

}  // namespace

std::map<std::string, double> VirtualCouplingMetrics(const Recording& rec, const VirtualRunFacts& f) {
  std::map<std::string, double> out;
  out["limit_violations"] = static_cast<double>(f.limit_violations);
  out["torque_saturations"] = static_cast<double>(f.torque_saturations);
  out["aborted"] = f.aborted ? 1 : 0;
  out["free_from"] = f.free_from;
  if (rec.rows() < 8) return out;
  const Eigen::VectorXd time = rec.Column("time");
  const double dt = time[1] - time[0];

  // velocity tracking over the whole run (the command the robot got vs what it did)
  double err2 = 0, cmd2 = 0, err_max = 0;
  for (const std::string& j : f.active) {
    const Eigen::VectorXd e = rec.Column("qd:" + j) - rec.Column("qd_des:" + j);
    err2 += e.squaredNorm();
    cmd2 += rec.Column("qd_des:" + j).squaredNorm();
    err_max = std::max(err_max, e.cwiseAbs().maxCoeff());
  }
  const double samples = static_cast<double>(rec.rows() * f.active.size());
  out["track_err_rms"] = std::sqrt(err2 / samples);
  out["track_err_max"] = err_max;
  if (cmd2 > 0) out["track_err_rel"] = std::sqrt(err2 / cmd2);

  const double period = f.omega_nominal > 0 ? 2 * M_PI / f.omega_nominal : 0;
  const auto [first, last] = Window(time, f.free_from, INFINITY);
  const Eigen::Index rows = last - first;
  if (rows >= 8) {
    const Eigen::MatrixXd ee = rec.Columns({"ee:x", "ee:y", "ee:z"}).middleRows(first, rows);
    const PrincipalAxes pca = PrincipalComponents(ee);
    if (pca.variances[0] > 0) {
      out["ee_straightness"] = pca.variances[1] / pca.variances[0];
      out["ee_planarity"] = pca.variances[2] / pca.variances[0];
    }
    if (f.push_direction) out["ee_align_push"] = AlignmentWith(ee, *f.push_direction);
    if (f.mobility_direction) out["ee_align_mobility"] = AlignmentWith(ee, *f.mobility_direction);

    std::vector<SinusoidFit> fits;
    double fit_min = 1, omega_sum = 0;
    for (const std::string& j : f.active) {
      fits.push_back(FitSingleSinusoid(rec.Column("qd:" + j).segment(first, rows), dt));
      fit_min = std::min(fit_min, fits.back().fit);
      omega_sum += fits.back().omega;
    }
    out["fit_min_active"] = fit_min;
    out["omega_common"] = omega_sum / static_cast<double>(fits.size());
    out["freq_spread_active"] = FrequencySpread(fits);

    // closure and repeatability need more than one period in the window
    if (period > 0 && static_cast<double>(rows) >= std::floor(period / dt) + 4) {
      for (const std::string& j : f.active) {
        Eigen::MatrixXd phase(rows, 2);
        phase.col(0) = rec.Column("q:" + j).segment(first, rows);
        phase.col(1) = rec.Column("qd:" + j).segment(first, rows) / f.omega_nominal;
        out["closure:" + j] = OrbitClosure(phase, dt, period);
      }
      if (f.ellipse) out["ellipse_repeatability"] = OrbitClosure(ee, dt, period);
    }
    if (f.ellipse) out["ellipse_residual"] = FitPlanarEllipse(ee).residual;
  }

  if (f.draw_direction && period > 0) AddSlingshotMetrics(rec, f, period, out);

  if (f.hold_begin && f.hold_end && period > 0) {
    const auto [b0, b1] = Window(time, *f.hold_begin - period, *f.hold_begin);
    const auto [a0, a1] = Window(time, *f.hold_end, INFINITY);
    if (b1 > b0) out["distal_share_before"] = DistalShare(rec, f, b0, b1);
    if (a1 > a0) out["distal_share_after"] = DistalShare(rec, f, a0, a1);
  }
  return out;
}

}  // namespace xstiff
