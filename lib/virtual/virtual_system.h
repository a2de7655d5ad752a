// The virtual system of the hardware experiments, paper §3:
//
//   M(q)·q̂̈ + K(q̂)·(q̂ − q̂0) = τ_ext                                          Eq. (6)
//   q̇_des = ∫ M⁻¹(q)·(τ_ext − K(q̂)·(q̂ − q̂0)) dt                              Eq. (7)
//
// over the active joints only: M(q) is the active block of the robot's rigid-body mass matrix
// at the *measured* configuration q, K comes from any stiffness law of the core (the law sees
// q̂ and that M block), τ_ext is the measured external torque on the active joints. Integrated
// by semi-implicit (symplectic) Euler at the control rate: q̂̇ first, then q̂ with the new q̂̇ —
// it keeps the energy of the harmonic q̂̈ = −λ(q̂ − q̂0) bounded, with a frequency error of
// (ω·Δt)²/24 ≈ 4e-7 at ω = √10 and 1 kHz.
#pragma once

#include <Eigen/Dense>

#include "stiffness/stiffness_builder.h"

namespace xstiff {

class VirtualSystem {
 public:
  // built: the stiffness on the active joints (its q_ref is q̂0); q_hat_initial (n): q̂(0), the
  // measured active joint positions; q̂̇(0) = 0 (the robot starts at rest).
  VirtualSystem(BuiltStiffness built, const Eigen::VectorXd& q_hat_initial);

  // One step of dt (s): M_a (n x n) at the measured q, tau_ext (n) in N·m.
  void Step(const Eigen::MatrixXd& M_a, const Eigen::VectorXd& tau_ext, double dt);

  int size() const { return static_cast<int>(q_hat_.size()); }
  const std::vector<ScalarJoint>& joints() const { return built_.joints; }
  const BuiltStiffness& stiffness() const { return built_; }
  const Eigen::VectorXd& q_hat() const { return q_hat_; }      // rad
  const Eigen::VectorXd& qd_hat() const { return qd_hat_; }    // rad/s, the command q̇_des
  const Eigen::VectorXd& qdd_hat() const { return qdd_hat_; }  // rad/s², of the last step
  const Eigen::VectorXd& q_hat0() const { return built_.q_ref; }
  // ½ δᵀ K δ with δ = q̂ − q̂0 and the K of the last step, J (a potential only for constant K)
  double SpringEnergy() const;

 private:
  BuiltStiffness built_;
  Eigen::VectorXd q_hat_, qd_hat_, qdd_hat_, delta_, force_;
  Eigen::MatrixXd K_;
  Eigen::LDLT<Eigen::MatrixXd> M_factor_;
};

}  // namespace xstiff
