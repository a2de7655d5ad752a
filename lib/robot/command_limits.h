// The "necessary conditions" libfranka checks on a joint-velocity command (franka_interface.md):
// the commanded position, velocity, acceleration and jerk must stay inside the Panda's limits
// (panda.md §3). A violation is reported, never clipped: the real robot aborts the motion.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

namespace xstiff {

struct JointLimits {
  Eigen::VectorXd q_min, q_max;     // rad (n)
  Eigen::VectorXd velocity;         // rad/s (n)
  Eigen::VectorXd acceleration;     // rad/s² (n)
  Eigen::VectorXd jerk;             // rad/s³ (n)
};

struct LimitViolation {
  double time = 0;        // s
  std::string joint;
  std::string quantity;   // position | velocity | acceleration | jerk
  double value = 0;       // in the quantity's unit
  double limit = 0;
  std::string Describe() const;  // "joint4 velocity 2.31 rad/s exceeds 2.175 rad/s at t = 1.234 s"
};

// Checks the filtered command of each 1 kHz tick; accelerations and jerks are the backward
// differences of consecutive commands (zero before the first command, as the robot requires
// the motion to start from rest).
class CommandLimitCheck {
 public:
  CommandLimitCheck(JointLimits limits, std::vector<std::string> joint_names, double dt);

  // The first limit the command violates, if any.
  std::optional<LimitViolation> Check(const Eigen::VectorXd& q_d, const Eigen::VectorXd& qd_c, double time);

 private:
  JointLimits limits_;
  std::vector<std::string> names_;
  double dt_;                     // s between commands
  Eigen::VectorXd qd_prev_;       // rad/s, previous command
  Eigen::VectorXd qdd_prev_;      // rad/s², previous command acceleration
};

}  // namespace xstiff
