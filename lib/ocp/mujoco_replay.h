// The optimal control replayed in MuJoCo through the core stiffness plugin (Eq. (8), θ̇ = u).
//
// θ lives in mjData.act: a throw's prepared model (scenario_model.h PreparedModel) has one
// motor actuator per joint, `dyntype="integrator"` with zero gain and bias: act_dot = ctrl and no
// force. MuJoCo's RK4 integrates act with qpos and qvel, so every RK4 stage sees a consistent θ,
// and the spring τ = −K(q − θ) is the core SpringForce anchored at those act addresses
// (SpringAnchor::act_adr), bound around each mj_step by ScopedPassiveBinding.
//
// The control is held over each step as its exact mean ctrl = (1/Δt) ∫ u dt of the
// collocation's piecewise quadratic, so θ matches θ0 + ∫u at every step end; within a step θ
// moves linearly. The replay uses the scenario's timestep and integrator (1 ms RK4 by default).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "model/model.h"
#include "ocp/elastic_dynamics.h"
#include "ocp/throw_problem.h"
#include "record/constraint_activity.h"
#include "record/recording.h"
#include "scenario/scenario.h"

namespace xstiff {

// act addresses of the motor actuators of a throw's prepared model, one per joint (model order)
std::vector<int> MotorActAddresses(const mjModel* m, const std::vector<ScalarJoint>& joints);

struct ReplayOutcome {
  Recording recording;       // columns: ReplayColumns
  Eigen::VectorXd x_final;   // [θ, q, q̇] (3n) at the last step reached
  bool diverged = false;
  std::string reason;
  double stop_time = 0;      // s
  std::vector<std::string> warnings;
  std::vector<ConstraintActivity> constraints;  // what MuJoCo's constraints did (sim/constraint_log.h)
};

// time, q:, qd:, ee:x|y|z, E:kin, E:spring, E:gravity, E:total (the core columns), then
// theta:<j>, u:<j>, ee:speed, ocp:q:<j>, ocp:qd:<j>, ocp:ee:speed (the collocation interpolant
// at the same times), E_cross:<j> (throw_energies.h), E:kin:<body>; with a motor side (Eq. 9)
// then thetad:<j>, tau:<j>, E:motor (also in E:total), P:motor, W:motor; with a variable
// stiffness (vsa_states = ns > 0) then vsa:s<j> (λ or k_j, the schedule the spring follows) and
// P:stiffness (p_stiffness = ½ (θ − q)ᵀ K̇ (θ − q), stiffness_power.h); E:spring is ½ δᵀK(s)δ
std::vector<std::string> ReplayColumns(const mjModel* m, const std::vector<ScalarJoint>& joints,
                                       bool motor_side = false, int vsa_states = 0);

// The motors a replay runs with: Eq. (9) with the velocity loop of Eq. (11) tracking θ̇_d = u.
// θ̇(0) = 0, the motors at rest with the links; the ideal model's θ̇ jumps to u(0) instead, so
// the loop lags through a boundary layer of about B/K_P.
struct LoopMotors {
  Eigen::MatrixXd B;   // (n x n) kg·m²
  Eigen::VectorXd kp;  // (n) N·m·s/rad
};

// How many parts the scenario's step is split into for a loop of gain kp (every motor; 0: the
// scenario's motors.kp): RK4 at p·h ≤ 0.25 on the fastest rate p of the motor side
// (sim/timestep_advice.h HighestMotorModeFrequency), so the loop's boundary layer is resolved.
int LoopSubsteps(const Scenario& s, double kp);

// Replays traj (from x(0) = traj.x.row(0)) over [0, T] with the scenario's stiffness (with
// optimal_control.vsa: K(s(t)) of traj at every RK4 stage, vsa_spring.h),
// sampling at record.rate. ocp_model evaluates the collocation interpolant for the ocp: columns.
// With `motors:` velocity_loop, through the scenario's loop (LoopMotors from motors:), its
// step split by LoopSubsteps(s, 0) (metrics.json `motor_replay_timestep`).
ReplayOutcome ReplayThrow(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj);

// The same through a given loop, each of the scenario's steps split into `substeps` (a fast
// loop pole needs a finer step than the scenario's; samples stay at record.rate). The
// scenario must have a motor side (its prepared model has the motors' θ, θ̇).
ReplayOutcome ReplayThrowThroughLoop(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                                     const LoopMotors& motors, int substeps);

}  // namespace xstiff
