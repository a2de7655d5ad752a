// What a scenario's `optimal_control:` section asks for: the throw of paper Eq. (13)-(14)
// on the elastic-joint dynamics of Eq. (12), K from the scenario's `stiffness:`. Plain data,
// parsed and validated by optimal_control_section.cc; lib/ocp turns it into a ThrowProblem.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "stiffness/vsa_family.h"

namespace xstiff {

// the scalar maximised at T, v = J(q(T)) q̇(T) of record.site:
//   speed ‖v‖ (m/s) | speed_squared ‖v‖² | direction dᵀv with d = direction (normalised)
enum class OcpObjective { kSpeed, kSpeedSquared, kDirection };
inline constexpr EnumName<OcpObjective> kOcpObjectiveNames[] = {
    {OcpObjective::kSpeed, "speed"}, {OcpObjective::kSpeedSquared, "speed_squared"}, {OcpObjective::kDirection, "direction"}};
// exact (second differences on MuJoCo) | lbfgs (Ipopt's L-BFGS)
enum class OcpHessian { kExact, kLbfgs };
inline constexpr EnumName<OcpHessian> kOcpHessianNames[] = {{OcpHessian::kExact, "exact"}, {OcpHessian::kLbfgs, "lbfgs"}};
// the KKT systems' solver: ldlt (xstiff's sparse LDLᵀ, ocp/sparse_ldlt.h) | mumps (Debian's MUMPS)
enum class OcpLinearSolver { kLdlt, kMumps };
inline constexpr EnumName<OcpLinearSolver> kOcpLinearSolverNames[] = {{OcpLinearSolver::kLdlt, "ldlt"},
                                                                      {OcpLinearSolver::kMumps, "mumps"}};
// none (Ipopt's gradient-based scaling) | bounds (a variable stiffness's s and w in units of
// their bounds: ocp/bound_scaling.h)
enum class OcpScaling { kNone, kBounds };
inline constexpr EnumName<OcpScaling> kOcpScalingNames[] = {{OcpScaling::kNone, "none"}, {OcpScaling::kBounds, "bounds"}};
// rest (stays at the trivial stationary point) | random
enum class OcpGuess { kRest, kRandom };
inline constexpr EnumName<OcpGuess> kOcpGuessNames[] = {{OcpGuess::kRest, "rest"}, {OcpGuess::kRandom, "random"}};

// `vsa:` a variable stiffness as a control of the throw (issue 30, stiffness/vsa_family.h):
// K(t) = Σ_j s_j(t) K_j, ṡ = w, min ≤ s_j ≤ max at every instant, |w_j| ≤ w_max; s(0) from the
// scenario's stiffness. Units of s: λ (1/s²) for coupled, k (N·m/rad) for the uncoupled kinds.
struct OcpVsaSpec {
  VsaKind kind = VsaKind::kCoupled;
  double min = 0;     // s_min > 0: K stays positive definite
  double max = 0;     // s_max ≥ min
  double w_max = 0;   // s per second, ≥ 0 (0: the fixed-stiffness throw)
};

struct OptimalControlSpec {
  double T = 1.0;                 // s, final time; the replay runs [0, T]
  int N = 100;                    // Hermite–Simpson intervals (2N + 1 grid points)
  double theta_dot_max = 2.0;     // rad/s, |u| = |θ̇| bound

  OcpObjective objective = OcpObjective::kSpeed;
  std::vector<double> direction = {1, 0, 0};  // world frame, for objective direction

  OcpHessian hessian = OcpHessian::kExact;
  OcpLinearSolver linear_solver = OcpLinearSolver::kLdlt;
  OcpScaling scaling = OcpScaling::kNone;  // bounds: only a throw with `vsa` has columns to scale
  OcpGuess guess = OcpGuess::kRandom;
  std::uint64_t seed = 1;         // random guesses: start s uses seed + s
  int multistart = 1;             // Ipopt runs; the best successful local optimum is kept

  std::vector<double> q_min, q_max;        // rad, per joint; empty = the model's joint ranges
  std::vector<double> link_velocity_max;   // rad/s, |q̇_i| per joint; empty = unbounded

  double tol = 1e-8;              // Ipopt tol
  int max_iter = 3000;            // Ipopt max_iter; hitting it is a failed run
  std::optional<OcpVsaSpec> vsa;  // none: K constant (Eq. 10)
  // 0: none; > N: the multistart's best solved once more on `refine` intervals, from its own
  // collocation interpolant (ocp/refine_throw.h): an optimum the N-grid does not resolve
  int refine = 0;
};

}  // namespace xstiff
