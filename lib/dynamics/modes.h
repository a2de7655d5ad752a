// Eigenmodes of the linearised spring-mass system, the generalized eigenproblem of Eq. (3):
//   λ_i M ζ_i = K ζ_i,   ω_i = √λ_i.
// For K = λ_s·M every λ_i equals λ_s (one resonance); for a diagonal K they differ.
#pragma once

#include <Eigen/Dense>

namespace xstiff {

struct Modes {
  Eigen::VectorXd lambda;   // (n) λ_i = ω_i², 1/s², ascending
  Eigen::VectorXd omega;    // (n) rad/s; NaN for λ_i < 0 (an unstable direction)
  Eigen::MatrixXd zeta;     // (n x n) columns ζ_i, mass-normalised: ζ_iᵀ M ζ_i = 1
};

// K symmetric, M symmetric positive definite. Throws InputError otherwise.
Modes SolveModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M);

}  // namespace xstiff
