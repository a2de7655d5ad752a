// Elastic-joint robot in singular-perturbation form, paper Eq. (8)-(12).
//
//   M(q) q̈ + h(q, q̇) + K (q − θ) = 0,   h(q, q̇) = C(q, q̇) q̇ + g(q)        Eq. (8)
//   θ̇ = u                                 (limit ε → 0 of Eq. (11))
//
//   x = [θ, q, q̇] (3n),  u = θ̇ (n),
//   f(x, u) = [u;  q̇;  a(θ, q, q̇)],  a = M(q)⁻¹ (−h(q, q̇) − K (q − θ))     Eq. (12)
//
// M(q) and h(q, q̇) come from MuJoCo on the MJCF model (one source of truth): the position
// stage (mj_kinematics, mj_comPos, mj_crb, mj_factorM) gives M, and mj_rne with flg_acc = 0
// after mj_comVel gives h (Coriolis, centrifugal and gravity). Passive forces of the model
// (its own springs, damping) are NOT part of h: mj_passive is never called, so a stiffness
// plugin installed in mjcb_passive does not leak in; the spring is the K of this struct.
//
// The Jacobian and the Hessian are exact (taped_acceleration.h: automatic differentiation of
// the same rigid-body terms on a tape, the tree checked against MuJoCo when the model is made)
// wherever the tree allows it: hinge and slide joints. Otherwise, or on request, they are
// finite differences on MuJoCo, exploiting the structure of Eq. (12):
//   ∂a/∂θ = M(q)⁻¹ K exactly (a is affine in θ),
//   ∂a/∂q̇ central differences (a is quadratic in q̇, so they are exact up to round-off),
//   ∂a/∂q central differences (the only truncation error; bounded by a test).
#pragma once

#include <memory>
#include <string>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "dynamics/kinematic_tree.h"
#include "model/model.h"
#include "ocp/taped_acceleration.h"

namespace xstiff {

// immutable: the MuJoCo model, the constant stiffness and the end-effector site
struct ElasticJointModel {
  const mjModel* m = nullptr;  // not owned
  Eigen::MatrixXd K;           // N·m/rad (n x n), constant, Eq. (10): lambda_s·M(q0) or diagonal
  int n = 0;                   // joints (= nv = nq: hinges and slides only)
  int site = -1;               // end-effector site id
  double fd_step = 1e-6;       // central-difference step for ∂a/∂q, ∂a/∂q̇ (rad, rad/s)
  double fd2_step = 2e-4;      // second-difference step for the Hessian (rad, rad/s)
  KinematicTree tree;          // the same model for automatic differentiation
  bool exact_derivatives = false;   // the tree stands for m (checked); false: finite differences
  std::string derivatives_note;     // why finite differences, when they are used
  // the tree's a(x) and site velocity on tapes (taped_acceleration.h), made with the model
  // when the tree stands for m; read-only, shared by copies of the model
  std::shared_ptr<const TapedAcceleration> taped_acceleration;
  std::shared_ptr<const TapedSiteVelocity> taped_site;
};

// mutable: MuJoCo's scratch and ours; one per thread
struct ElasticJointData {
  DataPtr d;
  Eigen::VectorXd h;        // N·m (n) bias h(q, q̇)
  Eigen::VectorXd r;        // N·m (n) right-hand side −h − K(q − θ)
  Eigen::VectorXd a;        // rad/s² (n)
  Eigen::MatrixXd MinvK;    // 1/s² (n x n) M(q)⁻¹ K at the current configuration
  Eigen::MatrixXd jacp;     // (3 x n) site translational Jacobian, row-major copy from MuJoCo
  TapeWork tape_work;       // the tapes' sweeps
};

// checks the model (hinge/slide joints only, site exists, K is n x n) and throws
// InputError with a how-to-fix message otherwise
ElasticJointModel MakeElasticJointModel(const mjModel* m, const Eigen::MatrixXd& K,
                                        const std::string& site = "ee");
ElasticJointData MakeElasticJointData(const ElasticJointModel& model);

// position stage at q: M(q) factorised in d, M(q)⁻¹K and site kinematics available
void SetConfiguration(const ElasticJointModel& model, ElasticJointData& data, const double* q);

// a = M(q)⁻¹(−h(q, q̇) − K(q − θ)) at the configuration last set; writes data.a
void AccelerationAtConfiguration(const ElasticJointModel& model, ElasticJointData& data,
                                 const double* theta, const double* qd);

// Eq. (12): xdot = f(x, u); x (3n), u (n), xdot (3n)
void Dynamics(const ElasticJointModel& model, ElasticJointData& data, const double* x,
              const double* u, double* xdot);

// a(x) (n) and its Jacobian A = ∂a/∂[θ, q, q̇] (n x 3n)
void AccelerationJacobian(const ElasticJointModel& model, ElasticJointData& data,
                          const double* x, Eigen::VectorXd& a, Eigen::MatrixXd& A);

// H = ∇²_x (μᵀ a(x)) (3n x 3n, symmetric) by second differences; the θθ and θq̇ blocks are
// exactly zero (a is affine in θ and its θ-coefficient M⁻¹K does not depend on q̇)
void AccelerationHessian(const ElasticJointModel& model, ElasticJointData& data,
                         const double* x, const double* mu, Eigen::MatrixXd& H);

// end-effector velocity v = J(q) q̇ (m/s), J the site's translational Jacobian, Eq. (14)
Eigen::Vector3d EeVelocity(const ElasticJointModel& model, ElasticJointData& data,
                           const double* q, const double* qd);

// motor positions at which the springs balance gravity at rest: θ0 = q0 + K⁻¹ g(q0)
// (Eq. (8) with q̇ = q̈ = 0; g from dynamics/rigid_body.h)
Eigen::VectorXd BalancedTheta(const ElasticJointModel& model, ElasticJointData& data,
                              const Eigen::VectorXd& q0);

}  // namespace xstiff
