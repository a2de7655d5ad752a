// Exact derivatives of Eq. (12) and of the end-effector velocity of Eq. (14) for a kinematic
// tree, by automatic differentiation on expression tapes (taped_acceleration.h) of the
// rigid-body terms in dynamics/tree_dynamics.h. They replace the finite differences on MuJoCo
// of elastic_dynamics.h, whose noise (about 1e-8 in ∂a/∂q) kept Ipopt's dual infeasibility
// above its tolerance. The values themselves still come from MuJoCo; tests hold the two to
// round-off.
//
//   a(x) = M(q)⁻¹(−h(q, q̇) − K(q − θ)),  x = [θ, q, q̇]
//   Jacobian  A = ∂a/∂x (n x 3n)
//   site      v = J(q)q̇ (3), ∂v/∂[q, q̇] (3 x 2n)
// These record a tape per call, for checks and one-off uses; the throw's iterations use the
// tapes an ElasticJointModel keeps (elastic_dynamics.h).
#pragma once

#include <Eigen/Dense>

#include "dynamics/kinematic_tree.h"

namespace xstiff {

void ExactAccelerationJacobian(const KinematicTree& tree, const Eigen::MatrixXd& K, const double* x,
                               Eigen::VectorXd& a, Eigen::MatrixXd& A);

struct SiteVelocityDerivatives {
  Eigen::Vector3d v;         // m/s
  Eigen::MatrixXd jacobian;  // (3 x 2n) ∂v/∂[q, q̇]
};

SiteVelocityDerivatives ExactSiteVelocity(const KinematicTree& tree, const double* q, const double* qd);

}  // namespace xstiff
