#include "virtual/virtual_system.h"

#include "common/errors.h"

namespace xstiff {

VirtualSystem::VirtualSystem(BuiltStiffness built, const Eigen::VectorXd& q_hat_initial)
    : built_(std::move(built)), q_hat_(q_hat_initial) {
  const int n = static_cast<int>(built_.joints.size());
  XSTIFF_CHECK(q_hat_.size() == n && built_.q_ref.size() == n);
  qd_hat_.setZero(n);
  qdd_hat_.setZero(n);
  delta_.setZero(n);
  force_.setZero(n);
  K_ = built_.K_ref;
}

void VirtualSystem::Step(const Eigen::MatrixXd& M_a, const Eigen::VectorXd& tau_ext, double dt) {
  delta_ = q_hat_ - built_.q_ref;
  if (!built_.law->IsConstant()) built_.law->Evaluate({q_hat_, M_a}, K_);
  force_ = tau_ext - K_ * delta_;
  M_factor_.compute(M_a);
  qdd_hat_ = M_factor_.solve(force_);  // Eq. (6) solved for q̂̈
  qd_hat_ += dt * qdd_hat_;            // Eq. (7): the integral is the velocity command
  q_hat_ += dt * qd_hat_;
}

double VirtualSystem::SpringEnergy() const {
  const Eigen::VectorXd delta = q_hat_ - built_.q_ref;
  return 0.5 * delta.dot(K_ * delta);
}

}  // namespace xstiff
