#include "metrics/mode_energy.h"

#include <cmath>
#include <limits>
#include <vector>

#include "dynamics/modes.h"

namespace xstiff {

double DominantModeEnergyShare(const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd, const Eigen::MatrixXd& M,
                               const Eigen::MatrixXd& K, const Eigen::VectorXd& q_ref) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Modes modes;
  try {
    modes = SolveModes(0.5 * (K + K.transpose()), 0.5 * (M + M.transpose()));
  } catch (const std::exception&) {
    return nan;  // M not positive definite, K not finite: no modes to project on
  }
  const Eigen::MatrixXd P = modes.zeta.transpose() * M;  // η = P (q − q_ref)
  const Eigen::MatrixXd eta = (q.rowwise() - q_ref.transpose()) * P.transpose();
  const Eigen::MatrixXd eta_dot = qd * P.transpose();
  const int n = static_cast<int>(modes.lambda.size());
  Eigen::VectorXd energy(n);
  for (int i = 0; i < n; ++i) {
    // |λ|: an unstable direction (λ < 0, gravity) still holds the energy of its motion
    energy[i] = 0.5 * (eta_dot.col(i).squaredNorm() + std::abs(modes.lambda[i]) * eta.col(i).squaredNorm()) / q.rows();
  }
  const double total = energy.sum();
  if (!(total > 0) || !std::isfinite(total)) return nan;
  // modes of one λ are one frequency (λ ascending: neighbours)
  const double scale = modes.lambda.cwiseAbs().maxCoeff();
  double best = 0, group = energy[0];
  for (int i = 1; i <= n; ++i) {
    if (i < n && std::abs(modes.lambda[i] - modes.lambda[i - 1]) <= 1e-6 * scale) {
      group += energy[i];
      continue;
    }
    best = std::max(best, group);
    if (i < n) group = energy[i];
  }
  return best / total;
}

}  // namespace xstiff
