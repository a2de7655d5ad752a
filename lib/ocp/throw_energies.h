// Energies of the elastic-joint throw, per link and per coupling term.
//
// Spring potential ½ δᵀK δ with δ = q − θ. For the paper's 2-joint K = [k1 k3; k3 k2]
// (Eq. (15)) it splits into ½k1δ1² + ½k2δ2² + k3δ1δ2, and §5.1 reads the coupling through
//   E_cross,1 = k3 (θ2 − q2)²   (Eq. (16)),   E_cross,2 = k3 (θ1 − q1)²   (Eq. (17)):
// the energy that the deflection of the *other* joint stores through the coupling. For n
// joints we define, in the same spirit,
//   E_cross,i = Σ_{j≠i} K_ij (θ_j − q_j)²        (J; signed, K_ij may be negative)
// which is Eq. (16)-(17) for n = 2 and zero for every joint of a diagonal K.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>

namespace xstiff {

// E_cross,i (n) for K (n x n), θ and q (n)
Eigen::VectorXd CrossCouplingEnergies(const Eigen::MatrixXd& K, const Eigen::VectorXd& theta,
                                      const Eigen::VectorXd& q);

// kinetic energy of each body b = 1..nbody−1 (nbody − 1), J: ½ m_b ‖v_com‖² + ½ ωᵀ I_b ω in the
// body's principal frame. Needs the position and velocity stages (mj_comPos, mj_comVel) of d.
// They sum to ½ q̇ᵀ M q̇.
Eigen::VectorXd LinkKineticEnergies(const mjModel* m, const mjData* d);

}  // namespace xstiff
