// A random start for the throw with torque-controlled motors (Eq. 8-9) that is in motion,
// consistent with the full dynamics, and near its bounds.
//
// A random τ(t) integrated open loop is neither: for a light motor (B = 1e-3 kg·m², tau_max
// 200 N·m) θ̈ = B⁻¹(τ − K(θ − q)) drives θ̇ to ~1000 rad/s against a bound of 2, and Ipopt, pushed
// far from the feasible set, ended Infeasible_Problem_Detected on every start (measured on Fig.
// 10, N = 30). So the random part is the motor speed the ideal guess uses, θ̇_d(t), and τ is
// what a motor velocity loop would apply to follow it:
//   τ = clip(K(θ − q) + B (θ̇_d(t) − θ̇)/t_c, ±tau_max),   t_c = h (one collocation interval:
// the quickest change the grid's piecewise-quadratic τ represents),
// so that, unclipped, θ̇ relaxes to θ̇_d with the time constant t_c whatever B is. The states
// are Eq. (8)-(9) integrated by RK4 under that τ; the guess's τ is the law at the grid points.
#pragma once

#include <Eigen/Dense>

#include "ocp/elastic_dynamics.h"
#include "ocp/motor_dynamics.h"
#include "ocp/trajectory_rollout.h"

namespace xstiff {

struct MotorGuess {
  Eigen::MatrixXd x;    // (samples x 4n) [θ, q, q̇, θ̇]
  Eigen::MatrixXd tau;  // (samples x n) N·m
};

// from x0 (4n) over the ascending `samples` (within [0, T]) in RK4 steps of at most dt
MotorGuess MotorRateLoopRollout(const ElasticJointModel& model, ElasticJointData& data, const MotorRow& row,
                                const Eigen::MatrixXd& B, const Eigen::VectorXd& tau_max, const Eigen::VectorXd& x0,
                                const ControlFunction& theta_dot_d, double t_c, const Eigen::VectorXd& samples,
                                double dt);

}  // namespace xstiff
