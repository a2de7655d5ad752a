// User-facing checks of a ThrowProblem: each message says what was wrong and how to fix it.
#include "ocp/throw_problem.h"

#include <cmath>

#include <IpReturnCodes.hpp>

#include "common/errors.h"

namespace xstiff {

namespace {

void Require(bool ok, const std::string& message) {
  if (!ok) throw InputError("optimal control: " + message);
}

}  // namespace

void ValidateThrowProblem(const ThrowProblem& p, const mjModel* m) {
  Require(m != nullptr, "no model; set ThrowProblem::model");
  const long n = m->nv;
  const std::string nv = std::to_string(n);
  Require(p.K.rows() == n && p.K.cols() == n, "K must be " + nv + "x" + nv + " (nv of the model)");
  Require(p.K.isApprox(p.K.transpose(), 1e-12), "K must be symmetric");
  Require(p.K.llt().info() == Eigen::Success, "K must be positive definite");
  Require(p.q0.size() == n, "q0 must have nv = " + nv + " entries");
  Require(p.T > 0, "T must be positive (s)");
  Require(p.N >= 1, "N (collocation intervals) must be at least 1");
  Require(p.theta_dot_max > 0, "theta_dot_max must be positive (rad/s)");
  Require(p.q_min.size() == 0 || p.q_min.size() == n, "q_min must be empty or have nv entries");
  Require(p.q_max.size() == 0 || p.q_max.size() == n, "q_max must be empty or have nv entries");
  Require(p.qd_max.size() == 0 || (p.qd_max.size() == n && p.qd_max.minCoeff() > 0),
          "link velocity bounds must be empty or nv positive values (rad/s)");
  Require(p.multistart >= 1, "multistart must be at least 1");
  Require(p.objective != ObjectiveKind::kDirection || p.direction.norm() > 0,
          "direction must be nonzero for the direction objective");
  if (p.motor) {
    // Eq. (9): B θ̈ = τ − K(θ − q) needs an invertible, physical B
    const Eigen::MatrixXd& B = p.motor->B;
    Require(B.rows() == n && B.cols() == n, "the motor inertia B must be " + nv + "x" + nv + " (kg·m²)");
    Require(B.allFinite() && B.isApprox(B.transpose(), 1e-12), "the motor inertia B must be symmetric");
    Require(B.llt().info() == Eigen::Success, "the motor inertia B must be positive definite (kg·m²)");
    Require(p.motor->tau_max.size() == n && p.motor->tau_max.allFinite() && p.motor->tau_max.minCoeff() > 0,
            "the torque limits must be nv = " + nv + " positive values (N·m)");
  }
  if (p.vsa) {
    const VsaOcp& v = *p.vsa;
    const long ns = v.ns();
    Require(!p.motor, "a variable stiffness (vsa) works with ideal motors only; remove motors or vsa");
    Require(ns >= 1, "vsa needs at least one stiffness matrix K_j");
    for (const Eigen::MatrixXd& Kj : v.basis) {
      Require(Kj.rows() == n && Kj.cols() == n && Kj.allFinite() && Kj.isApprox(Kj.transpose(), 1e-12),
              "each vsa matrix K_j must be a symmetric " + nv + "x" + nv + " matrix");
    }
    Require(v.s0.size() == ns && v.s_min.size() == ns && v.s_max.size() == ns, "vsa s0, min, max need one value per K_j");
    Require(v.s_min.allFinite() && v.s_max.allFinite() && v.s_min.minCoeff() > 0,
            "vsa min must be positive: the spring must stay positive definite");
    Require((v.s_min.array() <= v.s_max.array()).all(), "vsa min must not exceed vsa max");
    Require((v.s0.array() >= v.s_min.array()).all() && (v.s0.array() <= v.s_max.array()).all(),
            "the scenario's stiffness must lie within [vsa min, vsa max]");
    Require(std::isfinite(v.w_max) && v.w_max >= 0, "vsa w_max must be zero or positive");
    Require((v.K(v.s0.data()) - p.K).norm() <= 1e-9 * (1 + p.K.norm()), "K must equal K(s0) of the vsa");
  }
  if (p.initial_guess == InitialGuessKind::kGiven) {
    const long points = 2L * p.N + 1;
    const long ns = p.vsa ? p.vsa->ns() : 0;
    const long nx = (p.motor ? 4 : 3) * n + ns;
    Require(p.guess.x.rows() == points && p.guess.x.cols() == nx &&
                p.guess.u.rows() == points && p.guess.u.cols() == n + ns,
            std::string("the given guess must have 2N+1 rows of ") +
                (p.motor ? "[theta, q, qd, theta_dot] (4nv) and tau (nv)" : "[theta, q, qd] (3nv) and u (nv)") +
                "; pass a previous solution of the same N");
  }
}

Eigen::MatrixXd VsaOcp::K(const double* s) const {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(basis.at(0).rows(), basis.at(0).cols());
  for (int j = 0; j < ns(); ++j) K += s[j] * basis[j];
  return K;
}

const char* ToString(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kSpeed: return "speed";
    case ObjectiveKind::kSpeedSquared: return "speed_squared";
    case ObjectiveKind::kDirection: return "direction";
  }
  return "?";
}

const char* ToString(HessianKind kind) {
  switch (kind) {
    case HessianKind::kFiniteDifference: return "finite-difference";
    case HessianKind::kLimitedMemory: return "limited-memory";
  }
  return "?";
}

const char* IpoptStatusName(int status) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(status)) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Ipopt_Status";
}

}  // namespace xstiff
