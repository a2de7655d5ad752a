// Checks a stiffness matrix before any simulation uses it.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace xstiff {

// K must be finite and symmetric (relative 1e-9), and positive definite — unless
// allow_indefinite, when the total linearised stiffness K + G must be positive definite
// (an indefinite K is realisable by a controller, never by a passive spring: a warning says so).
// Throws InputError naming what failed; returns warnings.
std::vector<std::string> CheckStiffness(const Eigen::MatrixXd& K, const Eigen::MatrixXd& G, bool allow_indefinite);

// Smallest eigenvalue of a symmetric matrix.
double MinEigenvalue(const Eigen::MatrixXd& A);

}  // namespace xstiff
