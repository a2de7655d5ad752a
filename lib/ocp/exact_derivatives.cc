// Exact derivatives of a tree's rigid-body terms through a tape recorded for the call (see
// exact_derivatives.h). Until this round they were forward-mode dual numbers (Eigen's
// AutoDiffScalar, one fixed-size instantiation per joint count): about 2-5x slower per point
// than the tape, and the single heaviest file to compile (38 s, 1.7 GB).
#include "ocp/exact_derivatives.h"

#include <vector>

#include "ocp/taped_acceleration.h"

namespace xstiff {

void ExactAccelerationJacobian(const KinematicTree& tree, const Eigen::MatrixXd& K, const double* x,
                               Eigen::VectorXd& a, Eigen::MatrixXd& A) {
  TapeWork work;
  TapedAcceleration(tree, K).Jacobian(x, a, A, work);
}

SiteVelocityDerivatives ExactSiteVelocity(const KinematicTree& tree, const double* q, const double* qd) {
  std::vector<double> y(q, q + tree.n);
  y.insert(y.end(), qd, qd + tree.n);
  SiteVelocityDerivatives out;
  TapeWork work;
  TapedSiteVelocity(tree).Jacobian(y.data(), out.v, out.jacobian, work);
  return out;
}

}  // namespace xstiff
