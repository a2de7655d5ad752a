// Continuous-time readings of a collocated throw, and re-integration of Eq. (12).
//
// On interval k (t_k = k·h, τ = t − t_k ∈ [0, h]) Hermite–Simpson represents
//   u(t) = the quadratic through u_a, u_m, u_b                (Kelly 2017, §4.3)
//   x(t) = x_a + f_a τ + ½(−3f_a + 4f_m − f_b) τ²/h + ⅓(2f_a − 4f_m + 2f_b) τ³/h²
// i.e. ẋ(t) is the quadratic through f_a, f_m, f_b, so x(t_k + h) − x_a is the Simpson sum of
// the defect. θ, q, q̇ integrated from u(t) by classic RK4 (Rk4Rollout) check the
// transcription against the continuous dynamics.
#pragma once

#include <functional>

#include <Eigen/Dense>

#include "ocp/elastic_dynamics.h"
#include "ocp/motor_dynamics.h"
#include "ocp/throw_problem.h"

namespace xstiff {

using ControlFunction = std::function<Eigen::VectorXd(double t)>;  // rad/s (n); τ (N·m) with motors

// With `motor` (torque-controlled motors, motor_dynamics.h) x is [θ, q, q̇, θ̇] (4n), u is τ and f
// is Eq. (8)-(9)'s; without it Eq. (12)'s.

// piecewise-quadratic control u(t) (n) of a collocated trajectory, t clamped to [0, T]
Eigen::VectorXd ControlAt(const Trajectory& traj, double t);

// ∫_{t0}^{t1} u(t) dt (n), rad, exact for the piecewise quadratic; 0 ≤ t0 ≤ t1 ≤ T
Eigen::VectorXd ControlIntegral(const Trajectory& traj, double t0, double t1);

// x(t) (3n, or 4n with motor, 3n + ns with vsa) from the cubic above; f at the interval's three
// points (with vsa, Eq. 12 at K(s): vsa_dynamics.h)
Eigen::VectorXd StateAt(const ElasticJointModel& model, ElasticJointData& data,
                        const Trajectory& traj, double t, const MotorRow* motor = nullptr,
                        const VsaOcp* vsa = nullptr);

// RK4 of ẋ = f(x, u(t)) from x0 over [0, T] in steps of at most dt; returns the states at the
// times in `samples` (ascending, within [0, T]) as rows (samples x 3n, or 4n with motor)
Eigen::MatrixXd Rk4Rollout(const ElasticJointModel& model, ElasticJointData& data,
                           const Eigen::VectorXd& x0, const ControlFunction& u,
                           const Eigen::VectorXd& samples, double dt, const MotorRow* motor = nullptr);

// final state of the re-integrated trajectory (θ from its control, RK4 with step dt)
Eigen::VectorXd ReplayFinalState(const ElasticJointModel& model, ElasticJointData& data,
                                 const Trajectory& traj, double dt);

}  // namespace xstiff
