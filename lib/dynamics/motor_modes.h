// Modes of the elastic-joint robot with its motors (Spong's model, 1987): the link side q and the
// motor side θ, n joints each, joined by the joint spring K,
//   M q̈ + K (q − θ) = 0,   B θ̈ + K (θ − q) = 0,
// with x = [q; θ] (2n) the generalized eigenproblem
//   λ_i 𝕄 ξ_i = 𝕂 ξ_i,   𝕄 = [M 0; 0 B],   𝕂 = [K −K; −K K],   ω_i = √λ_i.
// q = θ (the robot moving as one rigid body) stretches no spring: 𝕂 [v; v] = 0, n zero modes.
// The others keep the momentum M q + B θ at zero and live in the deflection δ = q − θ:
//   δ̈ = −(M⁻¹ + B⁻¹) K δ,   i.e.   λ μ δ = K δ   with the reduced inertia μ = (M⁻¹ + B⁻¹)⁻¹,
// so for K = λ_s·M and B = β·M all n share ω² = λ_s (1 + 1/β), and for 1 DoF ω² = k (1/m + 1/b).
// B → ∞ (motors that do not move) gives μ → M and Eq. (3) again.
#pragma once

#include <Eigen/Dense>

namespace xstiff {

struct MotorModes {
  Eigen::VectorXd lambda;  // (2n) λ_i = ω_i², 1/s², ascending; the zero modes exactly 0
  Eigen::VectorXd omega;   // (2n) rad/s; 0 for a zero mode, NaN for λ_i < 0 (unstable)
  Eigen::MatrixXd xi;      // (2n x 2n) columns ξ_i = [q; θ], mass-normalised: ξ_iᵀ 𝕄 ξ_i = 1
  Eigen::Array<bool, Eigen::Dynamic, 1> zero;  // (2n) mode i is a zero-frequency (rigid) mode
  int zero_modes = 0;      // how many: n for a nonsingular K without G (with G the rigid motion
                           // feels gravity: one zero mode per direction G does not stiffen)
};

// K: (n x n) the joint stiffness, symmetric; M: (n x n) the link inertia, symmetric positive
// definite; B: (n x n) the motor inertia (kg·m² for hinges, kg for slides), symmetric positive
// definite; G: (n x n) gravity's stiffness ∂g/∂q on the link side (added to 𝕂's q block: it
// acts on the links, not on the motors), or empty for none. Throws InputError for sizes that do
// not match, a B not symmetric or not positive definite, an M not positive definite.
MotorModes SolveMotorModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& G = Eigen::MatrixXd());

// (ω_max − ω_min) / mean ω over the non-zero modes (dynamics/modes.h FrequencySpread on them):
// 0 when they share one frequency; NaN when one is unstable or there is none.
double NonZeroFrequencySpread(const MotorModes& modes);

}  // namespace xstiff
