// The metrics of an optimal-control run (names listed by ThrowMetricNames, definitions in
// docs/optimal_control.md), merged into the run's metrics and gated by the same expectations.
//
//   solver      ipopt_status (Ipopt::ApplicationReturnStatus, 0 = Solve_Succeeded),
//               ipopt_iterations, objective, constraint_violation (max |defect|),
//               multistart_successes, exact_derivatives (1: automatic differentiation,
//               0: finite differences, why in the console); over the successful starts:
//               multistart_speed_min (m/s), multistart_speed_spread (v_max − v_min)/v_max,
//               multistart_at_best (starts within 1e-4 of the kept objective)
//   speed       ee_speed_final (collocation, m/s), ee_speed_replay (MuJoCo), replay_speed_error
//               |v_replay − v_ocp| / v_ocp, replay_state_error max |[q, q̇]_replay(T) − [q, q̇](T)|,
//               replay_q_error_max max_t |q_replay − q_ocp|, ee_speed_rigid_bound
//               θ̇_max Σ_i ‖J_i(q0)‖ (a rigid arm, q̇ = θ̇, at q0), ee_speed_ratio
//   bang-bang   u_at_bound:<j> (fraction of grid points with |u| ≥ θ̇_max − 1e-3; with
//               torque-controlled motors u is τ, read as τ_i/tau_max_i against 1),
//               control_at_bound_fraction (mean), u_switches:<j> (sign changes outside
//               |u| < θ̇_max/2), control_switches (sum)
//   sequence    qd_peak_time:<j>, link_speed_peak_time:<j> (s), proximo_distal (1 if the link
//               peak times strictly increase down the chain, else 0)
//   energy      kinetic_fraction_final E_kin/(E_kin + E_spring) at T (gravity left out: its zero
//               is arbitrary), e_cross_last_quarter:<j> max |E_cross,j| over t ≥ 3T/4,
//               e_cross_last_quarter_mean:<j> its mean there,
//               e_cross_last_quarter_ratio:<j> that over max_t |E_cross,j| (0 if never coupled)
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ocp/elastic_dynamics.h"
#include "ocp/mujoco_replay.h"
#include "ocp/throw_problem.h"

namespace xstiff {

std::map<std::string, double> ComputeThrowMetrics(const ThrowProblem& problem, const ThrowResult& result,
                                                  const ElasticJointModel& model, const ReplayOutcome& replay,
                                                  const std::vector<std::string>& joints);

// The metrics that are zero by the structure of K, not by the motion: E_cross,i (Eq. 13) is
// Σ_{j≠i} of K_ij terms, so a joint whose row of K has no off-diagonal entry has E_cross,i ≡ 0
// (a diagonal K; K = λ·M(q0) where M(q0) decouples a joint). Metric → why, for metrics.json
// "not_applicable_metrics": such a zero is not evidence of "no energy flows back".
std::map<std::string, std::string> StructurallyZeroThrowMetrics(const Eigen::MatrixXd& K,
                                                                const std::vector<std::string>& joints);

}  // namespace xstiff
