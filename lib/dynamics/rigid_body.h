// Rigid-body terms of M(q) q̈ + C(q, q̇) q̇ + g(q) = τ evaluated by MuJoCo at a given state.
// These use a scratch mjData (they overwrite its state); they are not for the passive callback.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>

namespace xstiff {

// Full generalized state of a model (nq = nv for hinge/slide-only models).
void SetState(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

// M(q), dense (nv x nv).
Eigen::MatrixXd MassMatrix(const mjModel* m, mjData* d, const Eigen::VectorXd& q);

// g(q): generalized gravity force in the convention of Eq. (8) (left-hand side), (nv).
Eigen::VectorXd GravityTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& q);

// h(q, q̇) = C(q, q̇) q̇ + g(q), MuJoCo's qfrc_bias, (nv).
Eigen::VectorXd BiasTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

// G(q) = ∂g/∂q, the stiffness gravity adds to the linearisation (nv x nv), by central
// differences (step 1e-6 rad: g is smooth, truncation ~1e-12, round-off ~1e-10 relative).
// Symmetric for a conservative field; returned symmetrised.
Eigen::MatrixXd GravityStiffness(const mjModel* m, mjData* d, const Eigen::VectorXd& q);

}  // namespace xstiff
