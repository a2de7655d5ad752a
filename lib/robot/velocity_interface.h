// The Panda's joint-velocity interface as the paper's Eq. (7) used it (franka_interface.md):
// a 1 kHz loop in which the robot's own joint impedance controller tracks q̇_des.
//
//   q̇_c[k] = q̇_c[k−1] + α·(q̇_des[k] − q̇_c[k−1]),  α = 1 − exp(−2π·f_c·Δt)   command low-pass
//   q_d[k] = q_d[k−1] + Δt·q̇_c[k]                                           desired position
//   τ      = g(q) + K·(q_d − q) + D·(q̇_c − q̇),  |τ_i| ≤ τ_max,i                impedance + gravity
//
// K is the joint impedance the libfranka examples set ({3000, …, 2000} N·m/rad), D = 2ζ√(K·M_ii)
// at the initial configuration (ζ = 1: critically damped per joint). The −D·q̇ part is given to
// MuJoCo as joint damping, which Euler integrates implicitly: the stiff joint loop (≈ 640 rad/s on
// joint 7) then stays stable at a 1 ms step. The command is checked like libfranka's "necessary
// conditions" (command_limits.h); a violation is returned to the caller, never clipped.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "model/model.h"
#include "robot/command_limits.h"
#include "scenario/robot_spec.h"

namespace xstiff {

class JointVelocityInterface {
 public:
  // Resolves gains and limits (spec, else the model's <custom> numerics) for every joint of m,
  // and adds D to m->dof_damping. q_initial: qpos at the start (nq). Throws InputError.
  JointVelocityInterface(mjModel* m, const RobotSpec& spec, const Eigen::VectorXd& q_initial);

  // One control tick: filter q̇_des (nv), integrate q_d, check the limits.
  std::optional<LimitViolation> Command(const Eigen::VectorXd& qd_des, double time);

  // The torque to apply as qfrc_applied (nv) for the state in d (kinematics of mj_step1 done):
  // g(q) + K(q_d − q) + D·q̇_c, saturated so the motor torque (with the −D·q̇ damping) stays
  // within τ_max. Counts saturated ticks.
  void Torque(const mjModel* m, const mjData* d, Eigen::VectorXd& tau);

  double dt() const { return dt_; }                          // s per tick
  const Eigen::VectorXd& qd_command() const { return qd_c_; }  // rad/s, filtered command
  const Eigen::VectorXd& stiffness() const { return K_; }      // N·m/rad
  const Eigen::VectorXd& damping() const { return D_; }        // N·m·s/rad
  long torque_saturations() const { return saturations_; }

 private:
  double dt_ = 0.001;
  double alpha_ = 1;            // filter gain per tick
  Eigen::VectorXd K_, D_, tau_max_;
  Eigen::VectorXd q_d_, qd_c_;  // desired position (rad), filtered command (rad/s)
  std::optional<CommandLimitCheck> limits_;
  DataPtr scratch_;             // for M(q_initial)
  Eigen::VectorXd gravity_;     // N·m, g(q) scratch
  std::vector<mjtNum> jacp_;    // (3 x nv) COM Jacobian scratch
  long saturations_ = 0;
};

}  // namespace xstiff
