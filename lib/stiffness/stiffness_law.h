// A stiffness law: K as a pure function of the configuration, evaluated on the joints it acts
// on. The spring torque is τ = −K(q)(q − anchor) with anchor q_ref (a virtual spring to an
// equilibrium, §2) or the motor positions θ (an elastic joint, Eq. 8).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "stiffness/stiffness_spec.h"

namespace xstiff {

// What a law may depend on: the configuration of its joints and their block of M(q).
struct StiffnessInput {
  const Eigen::VectorXd& q;  // (n)
  const Eigen::MatrixXd& M;  // (n x n), valid only if the law NeedsMassMatrix()
};

class StiffnessLaw {
 public:
  virtual ~StiffnessLaw() = default;
  // Constant laws are evaluated once; the passive callback then only does a mat-vec.
  virtual bool IsConstant() const = 0;
  virtual bool NeedsMassMatrix() const = 0;
  // Writes K (n x n, preallocated). Must not allocate: it runs at every RK4 stage.
  virtual void Evaluate(const StiffnessInput& in, Eigen::MatrixXd& K) const = 0;
  virtual std::string Describe() const = 0;
};

// What a law's factory may use: the model and the reference configuration, with M and the
// gravity stiffness G = ∂g/∂q already evaluated there on the selected joints, and the state
// the run starts from on those joints.
struct LawContext {
  const mjModel* m = nullptr;
  int n = 0;                  // number of joints the law acts on
  Eigen::VectorXd q_ref;      // (n) rad
  Eigen::MatrixXd M_ref;      // (n x n) M(q_ref) block
  Eigen::MatrixXd G_ref;      // (n x n) ∂g/∂q at q_ref block; zero without gravity
  Eigen::VectorXd d_initial;  // (n) rad, q(0) − q_ref
  Eigen::VectorXd qd_initial; // (n) rad/s, q̇(0); zero when the caller gives none
};

// A law that never changes: diagonal, explicit matrix, scaled_inertia in fixed mode.
class ConstantStiffness : public StiffnessLaw {
 public:
  ConstantStiffness(Eigen::MatrixXd K, std::string description)
      : K_(std::move(K)), description_(std::move(description)) {}
  bool IsConstant() const override { return true; }
  bool NeedsMassMatrix() const override { return false; }
  void Evaluate(const StiffnessInput&, Eigen::MatrixXd& K) const override { K = K_; }
  std::string Describe() const override { return description_; }
  const Eigen::MatrixXd& K() const { return K_; }

 private:
  Eigen::MatrixXd K_;
  std::string description_;
};

}  // namespace xstiff
