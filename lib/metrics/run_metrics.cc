#include "metrics/run_metrics.h"

#include <cmath>

#include "metrics/directedness.h"
#include "metrics/mode_energy.h"
#include "metrics/orbit_closure.h"
#include "metrics/single_frequency.h"

namespace xstiff {

MetricValues ComputeMetrics(const Recording& full, const MetricInputs& in) {
  MetricValues values;
  if (full.rows() < 2) return values;
  const double dt = full.at(1, 0) - full.at(0, 0);
  const size_t first = static_cast<size_t>(std::lround(in.skip / dt));
  const Recording rec = full.Tail(first);
  // too short to say anything (or nothing to fit): expectations on missing metrics then fail
  if (rec.rows() < 8 || in.joints.empty()) return values;

  // single-frequency fit of each joint's velocity (docs/metrics.md: velocities, not positions,
  // reveal a fast mode that carries little displacement). A still joint is not fitted: under
  // K = λM a joint started at rest stays at rest, and its round-off motion (|q̇| ~ 1e-17 rad/s,
  // ε·|q̇| of the moving joints) would fit as a signal of arbitrary frequency. Still means its
  // peak |q̇| is below kStillFloor × the largest joint's peak |q̇|: 1e-9 sits 7 orders above
  // double round-off (ε ≈ 2e-16) and far below any motion a plot or a fit resolves.
  constexpr double kStillFloor = 1e-9;
  std::vector<double> peak;
  double largest = 0;
  for (const std::string& j : in.joints) {
    peak.push_back(rec.Column("qd:" + j).cwiseAbs().maxCoeff());
    largest = std::max(largest, peak.back());
  }
  std::vector<SinusoidFit> fits;
  double fit_min = 1;
  for (size_t i = 0; i < in.joints.size(); ++i) {
    const std::string& j = in.joints[i];
    if (peak[i] <= kStillFloor * largest) {
      values["still:" + j] = 1;
      continue;
    }
    const SinusoidFit fit = FitSingleSinusoid(rec.Column("qd:" + j), dt);
    values["fit:" + j] = fit.fit;
    values["omega:" + j] = fit.omega;
    fit_min = std::min(fit_min, fit.fit);
    fits.push_back(fit);
  }
  if (fits.empty()) return values;  // nothing moves: no fit to report
  values["fit_min"] = fit_min;
  values["freq_spread"] = FrequencySpread(fits);

  std::vector<std::string> q_names, phase_names;
  for (const std::string& j : in.joints) q_names.push_back("q:" + j);
  if (q_names.size() >= 2) values["directedness_q"] = Directedness(rec.Columns(q_names));
  values["directedness_ee"] = Directedness(rec.Columns({"ee:x", "ee:y", "ee:z"}));

  if (in.omega_nominal > 0) {
    // phase space (q, q̇/ω): both in rad, so a harmonic orbit at ω is a circle
    Eigen::MatrixXd phase(rec.rows(), 2 * in.joints.size());
    for (size_t i = 0; i < in.joints.size(); ++i) {
      phase.col(2 * i) = rec.Column("q:" + in.joints[i]);
      phase.col(2 * i + 1) = rec.Column("qd:" + in.joints[i]) / in.omega_nominal;
    }
    const double period = 2 * M_PI / in.omega_nominal;
    // OrbitClosure interpolates the shifted orbit with 4 points: it needs floor(P/dt) + 4 samples
    if (static_cast<double>(rec.rows()) >= std::floor(period / dt) + 4) {
      values["orbit_closure"] = OrbitClosure(phase, dt, period);
    }
  }
  if (!in.modal_joints.empty()) {
    std::vector<std::string> q_cols, qd_cols;
    for (const std::string& j : in.modal_joints) {
      q_cols.push_back("q:" + j);
      qd_cols.push_back("qd:" + j);
    }
    const double share = DominantModeEnergyShare(rec.Columns(q_cols), rec.Columns(qd_cols), in.M, in.K, in.q_ref);
    if (std::isfinite(share)) values["mode_energy_share"] = share;
  }
  values["energy_drift"] = RelativeDrift(rec.Column("E:total"));
  return values;
}

}  // namespace xstiff
