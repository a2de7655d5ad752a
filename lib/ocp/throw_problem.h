// The optimal throw, paper Eq. (13)-(14), as a plain value type, and what a solve returns.
//
//   min  J = −v_EE(x(T))   s.t.  ẋ = f(x, u) (Eq. (12)),  x(0) = [θ0, q0, 0],
//                                |u| ≤ θ̇_max,  q_min ≤ q ≤ q_max,  |q̇| ≤ q̇_max (optional),
//   θ0 = q0 + K⁻¹ g(q0) (the springs balance gravity at rest).
//
// Eq. (14) writes v_EE = J(q) q̇, a vector; the scalar maximised is a choice (ObjectiveKind).
//
// With torque-controlled motors (ThrowProblem::motor) the same problem on the full Eq. (8)-(9)
// dynamics (motor_dynamics.h): x = [θ, q, q̇, θ̇] (4n), u = τ (n), x(0) = [θ0, q0, 0, 0],
// |τ_i| ≤ tau_max_i, and |θ̇| ≤ θ̇_max becomes a bound on the state θ̇.
//
// With a variable stiffness (ThrowProblem::vsa, issue 30) K is a state too: K(s) = Σ_j s_j K_j
// with constant K_j, ṡ = w a control, s_min ≤ s ≤ s_max, |w| ≤ w_max; x = [θ, q, q̇, s],
// u = [θ̇, w], s(0) = s0 with K(s0) = K (so θ0 is the same). Coupled VSA: one K_1 = M(q0),
// s = λ; uncoupled: K_j = e_j e_jᵀ, s_j = k_j; common: K_1 = I, s = k.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "ocp/motor_dynamics.h"

namespace xstiff {

enum class ObjectiveKind {
  kSpeed,         // ‖J(q(T)) q̇(T)‖                m/s
  kSpeedSquared,  // ‖J(q(T)) q̇(T)‖²               m²/s² (smooth at rest)
  kDirection,     // dᵀ J(q(T)) q̇(T), d = direction  m/s
};

enum class HessianKind {
  kFiniteDifference,  // exact-ish: second differences of the Lagrangian on MuJoCo
  kLimitedMemory,     // Ipopt's L-BFGS
};

enum class LinearSolverKind {
  kLdlt,   // xstiff's sparse LDLᵀ with static pivots (sparse_ldlt.h, kkt_linear_solver.h)
  kMumps,  // Debian's MUMPS, as Ipopt ships it
};

enum class InitialGuessKind {
  kRest,    // x ≡ x(0), u ≡ 0: Ipopt stays at the trivial stationary point (speed 0)
  kRandom,  // random seeded control, states from integrating Eq. (12): starts from motion
  kGiven,   // ThrowProblem::guess
};

// a trajectory on the collocation grid (2N + 1 points: knots and midpoints)
struct Trajectory {
  Eigen::VectorXd time;  // s (2N+1)
  Eigen::MatrixXd x;     // (2N+1 x 3n) rows [θ, q, q̇]: rad, rad, rad/s;
                         // torque-controlled motors: (2N+1 x 4n) rows [θ, q, q̇, θ̇];
                         // variable stiffness: ns more columns s last
  Eigen::MatrixXd u;     // (2N+1 x n) θ̇: rad/s; torque-controlled motors: τ, N·m;
                         // variable stiffness: ns more columns w = ṡ last
};

// a stiffness that is a state of the throw: K(s) = Σ_j s_j basis_j (ThrowProblem::vsa)
struct VsaOcp {
  std::vector<Eigen::MatrixXd> basis;  // K_j, (n x n) each, symmetric positive semidefinite
  Eigen::VectorXd s0;                  // (ns) s(0): K(s0) = ThrowProblem::K
  Eigen::VectorXd s_min, s_max;        // (ns) bounds on s at every instant
  double w_max = 0;                    // |ṡ_j| ≤ w_max (units of s per second)
  int ns() const { return static_cast<int>(basis.size()); }
  Eigen::MatrixXd K(const double* s) const;  // Σ_j s_j K_j
};

struct ThrowProblem {
  const mjModel* model = nullptr;  // not owned; M(q), h(q, q̇), J(q) come from it
  std::string site = "ee";         // end-effector site of Eq. (14)

  Eigen::MatrixXd K;            // N·m/rad (n x n), constant, Eq. (10)
  Eigen::VectorXd q0;           // rad (n), rest configuration at t = 0
  double T = 1.0;               // s, final time
  int N = 100;                  // collocation intervals
  double theta_dot_max = 2.0;   // rad/s, |u| bound (with motor: the bound on the state θ̇)
  Eigen::VectorXd q_min, q_max; // rad (n); empty: the model's jnt_range where limited, else free
  Eigen::VectorXd qd_max;       // rad/s (n), |q̇_i| bound (the paper's box set X); empty: none
  // torque-controlled motors (Eq. 9, motor_dynamics.h); none: ideal motors, θ̇ = u (Eq. 12)
  std::optional<MotorOcp> motor;
  // variable stiffness (issue 30); none: K constant. Not with motor (Eq. 9's row would turn nonlinear)
  std::optional<VsaOcp> vsa;

  ObjectiveKind objective = ObjectiveKind::kSpeed;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // for kDirection (normalised)

  HessianKind hessian = HessianKind::kFiniteDifference;
  // exact derivatives of the dynamics and objective where the model allows them
  // (exact_derivatives.h), else finite differences on MuJoCo; false: finite differences always
  bool exact_derivatives = true;
  LinearSolverKind linear_solver = LinearSolverKind::kLdlt;
  // with vsa: s and w in units of their bounds, Ipopt's user scaling (bound_scaling.h); without
  // vsa it changes nothing (Ipopt's own gradient-based scaling)
  bool bound_scaling = false;
  InitialGuessKind initial_guess = InitialGuessKind::kRandom;
  std::uint64_t seed = 1;       // random guesses: start s uses seed + s
  Trajectory guess;             // for kGiven (same grid)
  int multistart = 1;           // starts; the best successful local optimum is returned

  // Ipopt
  double tol = 1e-8;
  int max_iter = 3000;
  int print_level = 0;
};

// one Ipopt run; a failed solve is kept, never dropped
struct SolveStats {
  int status = -999;                // Ipopt::ApplicationReturnStatus
  std::string status_name;
  bool success = false;             // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;
  double objective = 0;             // J at the returned point (minimised)
  double ee_speed = 0;              // m/s, ‖J(q(T)) q̇(T)‖ at the returned point
  double constraint_violation = 0;  // max |defect| (unscaled), recomputed on the returned point
  double wall_time = 0;             // s, OptimizeTNLP only
  // set when xstiff's LDLᵀ failed this start and MUMPS solved it again (solve_throw.cc)
  std::string linear_solver_note;
  std::uint64_t seed = 0;
};

struct ThrowResult {
  SolveStats stats;                 // of the returned start
  Trajectory trajectory;
  std::vector<SolveStats> starts;   // every start, in order
  int best_start = -1;
  bool exact_derivatives = false;   // the derivatives used (ThrowProblem::exact_derivatives)
  std::string derivatives_note;     // why finite differences, when they were used
  bool success() const { return stats.success; }
};

// throws InputError with what is wrong and how to fix it
void ValidateThrowProblem(const ThrowProblem& problem, const mjModel* m);

const char* ToString(ObjectiveKind kind);
const char* ToString(HessianKind kind);

// Ipopt::ApplicationReturnStatus as its enumerator name ("Solve_Succeeded", ...)
const char* IpoptStatusName(int status);

}  // namespace xstiff
