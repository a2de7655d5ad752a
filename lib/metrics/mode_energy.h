// How much of a motion's energy its dominant frequency carries: the motion projected on the
// modes of the linearised spring-mass system, Eq. (3), λ_i M ζ_i = K ζ_i.
//
// With Z the mass-normalised modes (Zᵀ M Z = I), the modal coordinates are η = Zᵀ M (q − q_ref),
// η̇ = Zᵀ M q̇, and mode i holds E_i = ½ η̇_i² + ½ λ_i η_i² (exact for the linear system, a
// first-order reading of the nonlinear one). Modes of one λ (within 1e-6 relative) are one
// frequency: under K = λ_s M every direction is a mode of λ_s, so the whole motion is one
// frequency whatever its shape. `mode_energy_share` is the time-mean energy of the frequency that
// holds the most over the time-mean of all: 1 for one resonance, ≈ 1/n for n equally excited
// distinct modes.
//
// freq_spread cannot tell a motion whose every joint is dominated by one stiff mode from one
// resonance (both fit one ω); the energy share can: the soft modes' energy stays visible.
#pragma once

#include <Eigen/Dense>

namespace xstiff {

// q, qd: (T x n) positions and velocities of the law's joints; M, K: (n x n) at q_ref.
// NaN when the motion holds no energy or the modes cannot be computed.
double DominantModeEnergyShare(const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd, const Eigen::MatrixXd& M,
                               const Eigen::MatrixXd& K, const Eigen::VectorXd& q_ref);

}  // namespace xstiff
