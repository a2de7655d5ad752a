// Eq. (12)'s link acceleration a(x) = M(q)⁻¹(−h(q, q̇) − K(q − θ)), x = [θ, q, q̇], recorded
// once on an expression tape (expression_tape.h) from the rigid-body terms of
// dynamics/tree_dynamics.h, with this problem's K folded in. Its Jacobian and the Hessian of
// μᵀa are exact, and cost a few sweeps of a tape a few hundred operations long: the
// derivatives the throw's Ipopt iterations take at every collocation point.
//   Jacobian  A = ∂a/∂x (n x 3n)
//   Hessian   ∇²(μᵀa) (3n x 3n, symmetric); its θθ and θq̇ blocks are zero (a is affine in
//             θ with the coefficient M⁻¹K), so only the q and q̇ directions are swept
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "dynamics/kinematic_tree.h"
#include "ocp/expression_tape.h"

namespace xstiff {

class TapedAcceleration {
 public:
  TapedAcceleration(const KinematicTree& tree, const Eigen::MatrixXd& K);

  void Jacobian(const double* x, Eigen::VectorXd& a, Eigen::MatrixXd& A);
  void Hessian(const double* x, const double* mu, Eigen::MatrixXd& H);
  int tape_size() const { return tape_.size(); }

 private:
  int n_ = 0;
  ExpressionTape tape_;
  std::vector<int> directions_;  // the inputs q and q̇
  Eigen::MatrixXd columns_;      // (3n x 2n) Hessian columns along the directions
};

}  // namespace xstiff
