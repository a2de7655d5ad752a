// The stiffness plugin: τ = −K(q)·(q − anchor) added to qfrc_passive on the law's joints.
// The anchor is a fixed equilibrium q_ref (a virtual spring, §2) or the motor positions θ of an
// elastic joint (Eq. 8), which MuJoCo integrates as actuator activations (θ̇ = u), so every
// RK4 stage sees the spring with a consistent θ.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "model/model.h"
#include "stiffness/passive_dispatch.h"
#include "stiffness/stiffness_law.h"

namespace xstiff {

struct SpringAnchor {
  Eigen::VectorXd q_ref;     // (n) rad; used when act_adr is empty
  std::vector<int> act_adr;  // (n) addresses of θ_i in d->act, for elastic joints
};

class SpringForce : public PassiveForce {
 public:
  SpringForce(const mjModel* m, std::vector<ScalarJoint> joints, std::unique_ptr<StiffnessLaw> law,
              SpringAnchor anchor);

  // Hot path: at most one mj_fullM (configuration-dependent laws) and one mat-vec; no allocation.
  void Add(const mjModel* m, mjData* d) override;

  // Diagnostics at the state held in d (position stage computed); these may allocate.
  Eigen::MatrixXd Stiffness(const mjModel* m, const mjData* d) const;  // (n x n)
  Eigen::VectorXd Torque(const mjModel* m, const mjData* d) const;     // (n) −K δ
  double Energy(const mjModel* m, const mjData* d) const;              // ½ δᵀ K δ, J

  // the torque −K δ the last Add() added, per joint (the stage's link torque; MotorSide reads it)
  const Eigen::VectorXd& last_torque() const { return tau_; }

  const StiffnessLaw& law() const { return *law_; }
  const std::vector<ScalarJoint>& joints() const { return joints_; }

 private:
  void Deflection(const mjData* d, Eigen::VectorXd& delta) const;
  void MassBlock(const mjModel* m, const mjData* d, std::vector<mjtNum>& full, Eigen::MatrixXd& M) const;

  std::vector<ScalarJoint> joints_;
  std::unique_ptr<StiffnessLaw> law_;
  SpringAnchor anchor_;
  bool constant_ = true;
  bool needs_mass_matrix_ = false;
  // scratch, sized once
  std::vector<mjtNum> full_M_;  // (nv x nv)
  Eigen::VectorXd q_, delta_, tau_;
  Eigen::MatrixXd M_, K_;
};

}  // namespace xstiff
