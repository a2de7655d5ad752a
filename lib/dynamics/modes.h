// Eigenmodes of the linearised spring-mass system, the generalized eigenproblem of Eq. (3):
//   λ_i M ζ_i = K ζ_i,   ω_i = √λ_i.
// For K = λ_s·M every λ_i equals λ_s (one resonance); for a diagonal K they differ.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace xstiff {

struct Modes {
  Eigen::VectorXd lambda;   // (n) λ_i = ω_i², 1/s², ascending
  Eigen::VectorXd omega;    // (n) rad/s; NaN for λ_i < 0 (an unstable direction)
  Eigen::MatrixXd zeta;     // (n x n) columns ζ_i, mass-normalised: ζ_iᵀ M ζ_i = 1
};

// K symmetric, M symmetric positive definite. Throws InputError otherwise.
Modes SolveModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M);

// (ω_max − ω_min) / mean ω over the modes, the definition of the `freq_spread` metric
// (metrics/single_frequency.h) applied to the predicted ω_i; 0 when all are equal, NaN when a
// mode is unstable (λ_i < 0).
double FrequencySpread(const Modes& modes);

// A subset a of the joints takes part (`joints:`, `xstiff modes --joints`): the law's K acts on
// a only; the rest b has no spring. With M (nv x nv) split into blocks over a and b:
//   held: the rest locked (a virtual run's inactive joints, held by the robot):
//           λ M_aa ζ = (K + G_aa) ζ
//   free: the rest moves freely (a free run). Without gravity no force acts on b, so
//           M_ba q̈_a + M_bb q̈_b = 0 → q̈_b = −M_bb⁻¹ M_ba q̈_a, and a sees the Schur complement
//           S = M_aa − M_ab M_bb⁻¹ M_ba:   λ S ζ = K ζ   (ζ over a, ζᵀ S ζ = 1).
//         S ≤ M_aa, so every ω rises, and K = λ_s·M_aa has one frequency only when M_ab = 0.
//         With gravity (G given) b has gravity's stiffness, and the whole linearisation is
//         solved: λ M ζ = (K ⊕ 0 + G) ζ over every dof (ζ of length nv).
struct SubsetModes {
  Modes held;                  // (na)
  Modes free;                  // (na), or (nv) when free_every_dof
  bool free_every_dof = false; // G given: the free case solved over every dof
  Eigen::MatrixXd S;           // (na x na) Schur complement M_aa − M_ab M_bb⁻¹ M_ba
  // the strongest inertial coupling of a to b: max |M_ij| / √(M_ii M_jj), i in a, j in b
  // (dimensionless, in [0, 1): 0 = the subset is inertially independent of the rest)
  double coupling = 0;
  int coupling_a = -1, coupling_b = -1;  // the pair's dof indices into M; -1 when b is empty
};

// K: (na x na) on a, in a's order; M: (nv x nv); a: distinct dof indices into M; G: (nv x nv)
// gravity stiffness, or empty for none. Throws InputError as SolveModes does.
SubsetModes SolveSubsetModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, const std::vector<int>& a,
                             const Eigen::MatrixXd& G = Eigen::MatrixXd());

}  // namespace xstiff
