// `robot:` — the emulated joint-velocity interface of the Panda (franka_interface.md): a 1 kHz
// loop tracking q̇_des with the joint impedance controller, gravity compensated, the command
// low-pass filtered and checked against the limits. Plain data, parsed by robot_section.cc.
#pragma once

#include <vector>

namespace xstiff {

struct RobotSpec {
  double control_rate = 1000;           // Hz, the libfranka callback rate (1/rate = whole timesteps)
  double filter_cutoff = 100;           // Hz, first-order low-pass on q̇_des; >= 1000 disables it
  std::vector<double> stiffness;        // N·m/rad joint impedance; empty = model's franka_joint_impedance
  double damping_ratio = 1;             // ζ: D_i = 2ζ√(K_i·M_ii(q_initial)), N·m·s/rad
  // one value per model joint; empty = the model's <custom> franka_*_limit numerics
  std::vector<double> velocity_limit;      // rad/s
  std::vector<double> acceleration_limit;  // rad/s²
  std::vector<double> jerk_limit;          // rad/s³
  std::vector<double> torque_limit;        // N·m (the commanded torque saturates there)
  bool abort_on_limit = true;           // a violated limit ends the motion, as on the real robot
};

}  // namespace xstiff
