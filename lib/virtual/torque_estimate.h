// The robot's external-torque estimate as the virtual system sees it (franka_interface.md:
// tau_ext_hat_filtered, filter undocumented). In simulation the true value is Jᵀ·F of the
// interaction forces; optionally white noise (seeded, local generator) and a first-order
// low-pass make it look like a real estimate:
//   y[k] = y[k−1] + β·(x[k] + w[k] − y[k−1]),  β = 1 − exp(−2π·f_c·Δt),  w ~ N(0, σ²)
#pragma once

#include <Eigen/Dense>
#include <random>

#include "scenario/virtual_spec.h"

namespace xstiff {

class ExternalTorqueEstimate {
 public:
  ExternalTorqueEstimate(const VirtualSpec& spec, int n, double dt);
  // The estimate after this tick's true torque (n), N·m.
  const Eigen::VectorXd& Update(const Eigen::VectorXd& tau_true);

 private:
  double beta_ = 1;   // 1 = unfiltered
  double sigma_ = 0;  // N·m
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::VectorXd y_;
};

}  // namespace xstiff
