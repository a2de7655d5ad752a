// The optimal throw with torque-controlled motors replayed in MuJoCo on the full Eq. (8)-(9).
//
// The scenario's Simulation (sim/simulation.h) with its motor side: θ and θ̇ are two "user"
// activations per motor that MuJoCo's RK4 integrates with qpos and qvel, θ̈ = B⁻¹(τ − K(θ − q))
// from stiffness/motor_side.h, and τ, for control: torque, is the ctrl of the rate actuator
// `xstiff_motor_rate:<joint>`. As ReplayThrow holds u, each step holds τ at the exact mean
// (1/Δt) ∫ τ dt of the collocation's piecewise-quadratic control over the step; a mean of a
// control within ±tau_max (control_shape.h bounds it between the points) stays within it.
// The ideal-motor replay is mujoco_replay.h; this one is only for ThrowProblem::motor.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ocp/elastic_dynamics.h"
#include "ocp/mujoco_replay.h"
#include "ocp/throw_problem.h"
#include "scenario/scenario.h"

namespace xstiff {

struct MotorReplayOutcome {
  ReplayOutcome replay;   // columns MotorReplayColumns; x_final [θ, q, q̇, θ̇] (4n)
  double tau_peak = 0;    // N·m, max over every step and motor of the applied |τ_i|
  double rate_peak = 0;   // rad/s, max over every step end and motor of |θ̇_i|
};

// ReplayColumns, then thetad:<j> (θ̇), tau:<j> (τ held over the step that ended at the sample;
// u:<j> is the collocation's τ(t) at the sample), E:motor (½θ̇ᵀBθ̇, in E:total), P:motor (θ̇ᵀτ)
std::vector<std::string> MotorReplayColumns(const mjModel* m, const std::vector<ScalarJoint>& joints);

// Replays traj (4n states, τ controls, from x(0) = traj.x.row(0)) over [0, T], sampling at
// record.rate; problem.motor must be set. ocp_model evaluates the collocation interpolant.
MotorReplayOutcome ReplayMotorThrow(const Scenario& s, const ElasticJointModel& ocp_model, const ThrowProblem& problem,
                                    const Trajectory& traj);

// motor_tau_peak (N·m) and motor_rate_peak (rad/s) of the replay (docs/metrics.md)
std::map<std::string, double> MotorThrowMetrics(const MotorReplayOutcome& outcome);

}  // namespace xstiff
