// The motor side of the throw with torque-controlled motors: Eq. (9) as a row of the OCP.
//
//   B θ̈ + K(θ − q) = τ                                                   Eq. (9)
//   x = [θ, q, q̇, θ̇] (4n),  u = τ (n),
//   f(x, u) = [θ̇;  q̇;  a(θ, q, q̇);  B⁻¹(τ − K(θ − q))]                 Eq. (8)-(9)
//
// θ̇ is last so that the first 3n columns of a trajectory keep the meaning they have for ideal
// motors (θ̇ = u, Eq. 12): the metrics, energies and replays read [θ, q, q̇] there either way.
// The motor row is linear in x and u, so its Jacobian is one constant (n x 3n) block over
// [θ, q, τ] and its Hessian is zero: nothing here is differentiated numerically.
#pragma once

#include <Eigen/Dense>

#include "ocp/elastic_dynamics.h"

namespace xstiff {

// the torque-controlled motors of a throw (ThrowProblem::motor)
struct MotorOcp {
  Eigen::MatrixXd B;        // kg·m² (n x n), motor inertia, symmetric positive definite
  Eigen::VectorXd tau_max;  // N·m (n), |τ_i| ≤ tau_max_i
};

// Eq. (9) solved for θ̈, with B⁻¹ formed once
struct MotorRow {
  Eigen::MatrixXd B_inverse;  // 1/(kg·m²) (n x n)
  Eigen::MatrixXd BinvK;      // 1/s² (n x n), B⁻¹K
  // ∂θ̈/∂[θ, q, τ] = [−B⁻¹K, B⁻¹K, B⁻¹] (n x 3n), constant
  Eigen::MatrixXd jacobian;
};

MotorRow MakeMotorRow(const Eigen::MatrixXd& B, const Eigen::MatrixXd& K);

// θ̈ = B⁻¹(τ − K(θ − q)) (n); theta, q, tau (n each)
Eigen::VectorXd MotorAcceleration(const MotorRow& row, const double* theta, const double* q, const double* tau);

// Eq. (8)-(9): xdot = f(x, τ) (4n) for x (4n), tau (n)
void FullDynamics(const ElasticJointModel& model, ElasticJointData& data, const MotorRow& row, const double* x,
                  const double* tau, double* xdot);

}  // namespace xstiff
