#include "virtual/torque_estimate.h"

#include <cmath>

namespace xstiff {

ExternalTorqueEstimate::ExternalTorqueEstimate(const VirtualSpec& spec, int n, double dt)
    : beta_(spec.tau_ext_filter > 0 ? 1.0 - std::exp(-2 * M_PI * spec.tau_ext_filter * dt) : 1.0),
      sigma_(spec.tau_ext_noise),
      rng_(spec.seed) {
  y_.setZero(n);
}

const Eigen::VectorXd& ExternalTorqueEstimate::Update(const Eigen::VectorXd& tau_true) {
  for (int i = 0; i < y_.size(); ++i) {
    const double measured = tau_true[i] + (sigma_ > 0 ? sigma_ * normal_(rng_) : 0.0);
    y_[i] += beta_ * (measured - y_[i]);
  }
  return y_;
}

}  // namespace xstiff
