// The rigid-body functions the throw differentiates, recorded once on expression tapes
// (expression_tape.h) from dynamics/tree_dynamics.h, with this problem's K folded in:
//   TapedAcceleration    Eq. (12)'s a(x) = M(q)⁻¹(−h(q, q̇) − K(q − θ)), x = [θ, q, q̇]
//     Jacobian  A = ∂a/∂x (n x 3n)
//     Hessian   ∇²(μᵀa) (3n x 3n, symmetric); its θθ and θq̇ blocks are zero (a is affine in
//               θ with the coefficient M⁻¹K), so only the q and q̇ directions are swept
//   With a variable stiffness (basis K_1..K_ns, issue 30) K = Σ_j s_j K_j and s are ns more
//   inputs, x = [θ, q, q̇, s]: A is (n x 3n + ns), the Hessian (3n + ns) square, swept along
//   q, q̇ and s (its θθ, θq̇, ss and sq̇ blocks are zero).
//   TapedSiteVelocity    Eq. (14)'s v = J(q) q̇ of the end-effector site, y = [q, q̇]
//     Jacobian  ∂v/∂y (3 x 2n)
// Exact, and a few sweeps of a tape a few hundred operations long per collocation point: the
// derivatives every Ipopt iteration of a throw takes (docs/optimal_control.md, "Speed").
// Read-only once made: share them between threads, each with its own TapeWork.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "dynamics/kinematic_tree.h"
#include "ocp/expression_tape.h"

namespace xstiff {

class TapedAcceleration {
 public:
  TapedAcceleration(const KinematicTree& tree, const Eigen::MatrixXd& K);
  // K(s) = Σ_j s_j basis_j, s the inputs 3n..3n + ns
  TapedAcceleration(const KinematicTree& tree, const std::vector<Eigen::MatrixXd>& basis);

  void Value(const double* x, Eigen::VectorXd& a, TapeWork& work) const;
  void Jacobian(const double* x, Eigen::VectorXd& a, Eigen::MatrixXd& A, TapeWork& work) const;
  void Hessian(const double* x, const double* mu, Eigen::MatrixXd& H, TapeWork& work) const;
  int tape_size() const { return tape_.size(); }

 private:
  void Record(const KinematicTree& tree, const Eigen::MatrixXd* K, const std::vector<Eigen::MatrixXd>& basis);

  int n_ = 0;
  int ns_ = 0;  // stiffness inputs
  ExpressionTape tape_;
  std::vector<int> directions_;  // the inputs q and q̇
};

class TapedSiteVelocity {
 public:
  explicit TapedSiteVelocity(const KinematicTree& tree);

  // v (3) and ∂v/∂[q, q̇] (3 x 2n) at y = [q, q̇]
  void Jacobian(const double* y, Eigen::Vector3d& v, Eigen::MatrixXd& jacobian, TapeWork& work) const;

 private:
  ExpressionTape tape_;
};

}  // namespace xstiff
