#include "robot/command_limits.h"

#include <cmath>
#include <sstream>

#include "common/errors.h"

namespace xstiff {

std::string LimitViolation::Describe() const {
  static const char* kUnits[] = {"rad", "rad/s", "rad/s²", "rad/s³"};
  const int u = quantity == "position" ? 0 : quantity == "velocity" ? 1 : quantity == "acceleration" ? 2 : 3;
  std::ostringstream s;
  s << joint << " " << quantity << " " << value << " " << kUnits[u] << (quantity == "position" ? " outside " : " exceeds ")
    << limit << " " << kUnits[u] << " at t = " << time << " s";
  return s.str();
}

CommandLimitCheck::CommandLimitCheck(JointLimits limits, std::vector<std::string> joint_names, double dt)
    : limits_(std::move(limits)), names_(std::move(joint_names)), dt_(dt) {
  const int n = static_cast<int>(names_.size());
  XSTIFF_CHECK(limits_.velocity.size() == n && limits_.acceleration.size() == n && limits_.jerk.size() == n);
  XSTIFF_CHECK(limits_.q_min.size() == n && limits_.q_max.size() == n && dt_ > 0);
  qd_prev_.setZero(n);
  qdd_prev_.setZero(n);
}

std::optional<LimitViolation> CommandLimitCheck::Check(const Eigen::VectorXd& q_d, const Eigen::VectorXd& qd_c,
                                                       double time) {
  std::optional<LimitViolation> violation;
  auto report = [&](int j, const char* quantity, double value, double limit) {
    if (!violation) violation = LimitViolation{time, names_[j], quantity, value, limit};
  };
  for (int j = 0; j < qd_c.size(); ++j) {
    const double qdd = (qd_c[j] - qd_prev_[j]) / dt_;
    const double jerk = (qdd - qdd_prev_[j]) / dt_;
    if (q_d[j] < limits_.q_min[j]) report(j, "position", q_d[j], limits_.q_min[j]);
    if (q_d[j] > limits_.q_max[j]) report(j, "position", q_d[j], limits_.q_max[j]);
    if (std::abs(qd_c[j]) > limits_.velocity[j]) report(j, "velocity", qd_c[j], limits_.velocity[j]);
    if (std::abs(qdd) > limits_.acceleration[j]) report(j, "acceleration", qdd, limits_.acceleration[j]);
    if (std::abs(jerk) > limits_.jerk[j]) report(j, "jerk", jerk, limits_.jerk[j]);
    qdd_prev_[j] = qdd;
    qd_prev_[j] = qd_c[j];
  }
  return violation;
}

}  // namespace xstiff
