// The spring of a variable-stiffness throw in the MuJoCo replay (issue 30):
//   τ = −K(s(t)) (q − θ),   K(s) = Σ_j s_j K_j,
// s(t) the collocation's own cubic: s_a + ∫ w over the interval, w the quadratic through
// w_a, w_m, w_b (trajectory_rollout.h), evaluated at the stage's time d->time. MuJoCo's RK4
// sets d->time to t + c_i·Δt at each stage, so every stage sees the K of its instant, the K the
// transcription integrated. θ is the integrator activation of the throw's prepared model, as
// for the fixed spring (mujoco_replay.h). Add() allocates nothing (the schedule is copied once).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "model/model.h"
#include "ocp/throw_problem.h"
#include "stiffness/passive_dispatch.h"

namespace xstiff {

class VsaSpring : public PassiveForce {
 public:
  // traj: the collocated throw, x = [θ, q, q̇, s], u = [θ̇, w]; act_adr: θ_i's activation (joint order)
  VsaSpring(const VsaOcp& vsa, const Trajectory& traj, const std::vector<ScalarJoint>& joints, std::vector<int> act_adr);

  void Add(const mjModel* m, mjData* d) override;

  // the torque K(s)(θ − q) the last Add() put on the links, per joint: what a motor side
  // (stiffness/motor_side.h, a velocity loop) feels back, −K(s)(θ − q), at the same stage
  const Eigen::VectorXd& last_torque() const { return tau_; }

  // at the state held in d, t = d->time (these may allocate)
  Eigen::VectorXd S(double t) const;                  // s(t) (ns)
  Eigen::VectorXd SDot(double t) const;               // w(t) (ns)
  Eigen::MatrixXd Stiffness(const mjData* d) const;   // K(s(t)) (n x n)
  double Energy(const mjData* d) const;               // ½ δᵀ K(s) δ, J
  double Power(const mjData* d) const;                // p_stiffness = ½ δᵀ K(w) δ, W (stiffness_power.h)

 private:
  void SInto(double t, Eigen::VectorXd& s) const;  // no allocation
  Eigen::VectorXd Deflection(const mjData* d) const;  // θ − q

  VsaOcp vsa_;
  Eigen::VectorXd time_;   // s (2N+1)
  Eigen::MatrixXd s_, w_;  // (2N+1 x ns) s and w at the grid points
  std::vector<int> qpos_adr_, dof_adr_, act_adr_;
  int n_ = 0;
  // scratch, sized once
  mutable Eigen::VectorXd s_now_, delta_, tau_;
  Eigen::MatrixXd K_;
};

}  // namespace xstiff
