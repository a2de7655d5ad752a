#include "scenario/motors_spec.h"

namespace xstiff {

Eigen::VectorXd MotorCommandAt(const MotorsSpec& spec, double t) {
  const int n = static_cast<int>(spec.joints.size());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  const auto& rows = spec.profile;
  if (rows.empty()) return c;
  size_t k = 0;
  while (k + 1 < rows.size() && rows[k + 1][0] <= t) ++k;
  const bool between = k + 1 < rows.size() && t > rows[k][0];
  const double w = between ? (t - rows[k][0]) / (rows[k + 1][0] - rows[k][0]) : 0;
  for (int i = 0; i < n; ++i) c[i] = between ? (1 - w) * rows[k][1 + i] + w * rows[k + 1][1 + i] : rows[k][1 + i];
  return c;
}

}  // namespace xstiff
