// `motors:`: Spong's motor side of the elastic joints, Eq. (9) B θ̈ + K(θ − q) = τ, and its
// control (stiffness/motor_side.h). Without the section, or with `control: ideal`, the motors
// are ideal, θ̇ = u (Eq. 12), and every run is what it was before motors existed.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "stiffness/motor_side.h"

namespace xstiff {

struct MotorsSpec {
  MotorControl control = MotorControl::kIdeal;
  std::vector<std::string> joints;  // the motors' joints: the stiffness law's, in its order
  Eigen::MatrixXd inertia;          // B (n x n) kg·m² (kg for a slide), symmetric positive definite;
                                    // written `b` (all), `[b1, …]` (diagonal) or `[[…], …]` (full)
  std::vector<double> kp;           // N·m·s/rad per motor, Eq. (11) K_P (velocity_loop only)
  // free runs: the command as a piecewise-linear profile, rows [t, c_1 … c_n] with t strictly
  // rising from ≥ 0, held after the last row: τ (N·m) for torque, θ̇_d (rad/s) for velocity_loop.
  // Empty: zero. A throw's velocity loop tracks the optimal u instead.
  std::vector<std::vector<double>> profile;
  std::vector<double> theta_rate;   // rad/s θ̇(0) per motor; empty = at rest
  // a throw with velocity_loop: the optimum replayed through the loop at each of these K_P
  // (N·m·s/rad, every motor), the singular-perturbation check (ocp/loop_sweep.h): loop_sweep.csv
  std::vector<double> loop_sweep;
  // N·m per motor, |τ_i| ≤ torque_limit_i: a throw with control: torque only (the Eq. 13-14
  // problem on the full Eq. 8-9 dynamics, ocp/motor_dynamics.h); written one value or one per motor
  std::vector<double> torque_limit;
  bool driven() const { return control == MotorControl::kTorque || control == MotorControl::kVelocityLoop; }
  bool has_motor_side() const { return control != MotorControl::kIdeal; }  // θ, θ̇ are states
};

// The profile's command at time t (n values): linear between rows, the first row before it,
// the last after it; zero when there is no profile.
Eigen::VectorXd MotorCommandAt(const MotorsSpec& spec, double t);

}  // namespace xstiff
