// Ipopt runs of the transcribed throw, with the status always reported.
#include "ocp/solve_throw.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <random>
#include <sstream>
#include <cstdlib>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "common/cancellation.h"
#include "common/errors.h"
#include "ocp/kkt_linear_solver.h"
#include "ocp/motor_guess.h"
#include "ocp/throw_nlp.h"
#include "ocp/trajectory_rollout.h"

namespace xstiff {

Trajectory RestGuess(const ThrowTranscription& transcription, double T) {
  const HermiteSimpsonLayout& layout = transcription.layout();
  Trajectory traj;
  const int points = layout.NumPoints();
  traj.time = Eigen::VectorXd::LinSpaced(points, 0, T);
  traj.x = transcription.x_init().transpose().replicate(points, 1);
  traj.u.setZero(points, layout.nu());  // with a variable stiffness w ≡ 0: s ≡ s0
  if (layout.motor) {
    // torque-controlled motors hold the springs that hold the links: τ = K(θ0 − q0) = g(q0)
    // makes the rest state an equilibrium of Eq. (9) as it is of Eq. (8)
    const Eigen::VectorXd& x0 = transcription.x_init();
    const int n = layout.n;
    const Eigen::VectorXd hold = transcription.model().K * (x0.head(n) - x0.segment(n, n));
    traj.u = hold.transpose().replicate(points, 1);
  }
  return traj;
}

Trajectory RandomGuess(const ThrowProblem& problem, ThrowTranscription& transcription,
                       std::uint64_t seed) {
  const HermiteSimpsonLayout& layout = transcription.layout();
  const int n = layout.n;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> amp(1, 3), omega(2, 12), phase(0, 2 * M_PI);
  Eigen::VectorXd a(n), w(n), phi(n);
  for (int i = 0; i < n; ++i) {
    a[i] = amp(rng);
    w[i] = omega(rng);
    phi[i] = phase(rng);
  }
  const double umax = problem.theta_dot_max;
  auto u = [&](double t) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = umax * std::clamp(a[i] * std::sin(w[i] * t + phi[i]), -1.0, 1.0);
    return v;
  };
  Trajectory traj = RestGuess(transcription, problem.T);
  ElasticJointData data = MakeElasticJointData(transcription.model());
  if (problem.motor) {
    // torque-controlled motors: the same random θ̇_d(t), followed by a velocity loop (motor_guess.h)
    const MotorRow row = MakeMotorRow(problem.motor->B, problem.K);
    const MotorGuess guess = MotorRateLoopRollout(transcription.model(), data, row, problem.motor->B,
                                                  problem.motor->tau_max, transcription.x_init(), u, transcription.h(),
                                                  traj.time, transcription.h() / 8);
    traj.x = guess.x;
    traj.u = guess.tau;
    return traj;
  }
  // with a variable stiffness the guess keeps s ≡ s0 (w ≡ 0, the columns RestGuess wrote):
  // the fixed-stiffness guess, K(s0) = K, so w_max = 0 starts where the fixed problem starts
  traj.x.leftCols(3 * n) = Rk4Rollout(transcription.model(), data, transcription.x_init().head(3 * n), u, traj.time,
                                      transcription.h() / 8);
  for (int j = 0; j < traj.time.size(); ++j) traj.u.row(j).head(n) = u(traj.time[j]).transpose();
  return traj;
}

SolveStats SolveOnce(const ThrowProblem& problem, ThrowTranscription& transcription,
                     const Eigen::VectorXd& z0, Eigen::VectorXd& z_out) {
  // Debian's sequential MUMPS keeps global state (two solves at once crash in
  // DMUMPS_LOAD_INIT), and batch runs put variants on a thread pool: one Ipopt solve per
  // process at a time. Held for the application's whole life, MUMPS's included.
  static std::mutex ipopt_mutex;
  const std::lock_guard<std::mutex> lock(ipopt_mutex);
  ReleaseKktFactorisations();  // the previous solve's, its application gone
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetIntegerValue("print_level", problem.print_level);
  app->Options()->SetNumericValue("tol", problem.tol);
  app->Options()->SetIntegerValue("max_iter", problem.max_iter);
  if (problem.linear_solver == LinearSolverKind::kLdlt) {
    RegisterKktLinearSolver();
    app->Options()->SetStringValue("linear_solver", "ma27");  // the entry points kkt_linear_solver.h registers
  } else {
    app->Options()->SetStringValue("linear_solver", "mumps");
  }
  app->Options()->SetStringValue("hessian_approximation",
                                 problem.hessian == HessianKind::kLimitedMemory
                                     ? "limited-memory" : "exact");
  // s and w in units of their bounds (bound_scaling.h): ThrowNlp::get_scaling_parameters
  if (problem.bound_scaling && problem.vsa) app->Options()->SetStringValue("nlp_scaling_method", "user-scaling");
  SolveStats stats;
  // no options file: a stray ipopt.opt in the working directory must not change results
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    stats.status = Ipopt::Invalid_Option;
    stats.status_name = "Initialize_Failed";
    z_out = z0;
    return stats;
  }
  Ipopt::SmartPtr<ThrowNlp> nlp = new ThrowNlp(transcription, z0);
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  stats.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.status = status;
  stats.status_name = IpoptStatusName(status);
  stats.success = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (Ipopt::IsValid(app->Statistics())) stats.iterations = app->Statistics()->IterationCount();
  z_out = nlp->z().size() == z0.size() ? nlp->z() : z0;
  stats.objective = transcription.Objective(z_out.data());
  stats.ee_speed = transcription.EeSpeed(z_out.data());
  stats.constraint_violation = transcription.MaxDefect(z_out.data());
  return stats;
}

namespace {

// The transcription's model for a problem, with finite differences when the problem asks.
ElasticJointModel ModelFor(const ThrowProblem& problem) {
  ValidateThrowProblem(problem, problem.model);
  ElasticJointModel model = MakeElasticJointModel(problem.model, problem.K, problem.site);
  if (!problem.exact_derivatives && model.exact_derivatives) {
    model.exact_derivatives = false;
    model.derivatives_note = "finite differences requested";
  }
  return model;
}

StartSolution SolveStart(const ThrowProblem& problem, ThrowTranscription& transcription, int s) {
  const std::uint64_t seed = problem.seed + s;
  Trajectory guess;
  if (s == 0 && problem.initial_guess == InitialGuessKind::kRest) {
    guess = RestGuess(transcription, problem.T);
  } else if (s == 0 && problem.initial_guess == InitialGuessKind::kGiven) {
    guess = problem.guess;
  } else {
    guess = RandomGuess(problem, transcription, seed);
  }
  StartSolution solution;
  const Eigen::VectorXd z0 = transcription.Pack(guess);
  solution.stats = SolveOnce(problem, transcription, z0, solution.z);
  if (!solution.stats.success && problem.linear_solver == LinearSolverKind::kLdlt) {
    // The LDLᵀ pivots statically (sparse_ldlt.h): on a KKT matrix it factorises badly the
    // inertia it reports may be wrong and Ipopt stalls. MUMPS pivots for stability; the start is
    // solved again with it from the same guess, and the metrics say so (a warning per start).
    ThrowIfInterrupted(" during Ipopt; the run was not written (starts already solved are kept for --resume)");
    ThrowProblem with_mumps = problem;
    with_mumps.linear_solver = LinearSolverKind::kMumps;
    const SolveStats failed = solution.stats;
    solution.stats = SolveOnce(with_mumps, transcription, z0, solution.z);
    std::ostringstream note;
    note << "xstiff's LDLT ended " << failed.status_name << " after " << failed.iterations
         << " iterations; MUMPS solved the start again: " << solution.stats.status_name << " after "
         << solution.stats.iterations << " iterations";
    solution.stats.linear_solver_note = note.str();
  }
  // not a failed solve; the starts solved before it stay saved (StartStore), for --resume
  ThrowIfInterrupted(" during Ipopt; the run was not written (starts already solved are kept for --resume)");
  solution.stats.seed = seed;
  return solution;
}

}  // namespace

bool StartMatchesProblem(const ThrowProblem& problem, const StartSolution& start) {
  const ElasticJointModel model = ModelFor(problem);
  ThrowTranscription transcription(problem, model);
  const int n = transcription.layout().NumVariables();
  if (start.z.size() != n || !start.z.allFinite()) return false;
  std::vector<double> lower(n), upper(n);
  transcription.Bounds(lower.data(), upper.data());
  for (int i = 0; i < n; ++i) {
    // Ipopt relaxes each bound by 1e-8 relative (bound_relax_factor); 1e-6 leaves margin
    const double margin = 1e-6 * (1 + std::max(std::abs(lower[i]), std::abs(upper[i])));
    if (std::isfinite(lower[i]) && start.z[i] < lower[i] - margin) return false;
    if (std::isfinite(upper[i]) && start.z[i] > upper[i] + margin) return false;
  }
  // the same code on the same point gives the same doubles; 1e-12 relative allows for nothing else
  auto same = [](double kept, double computed) {
    return std::isfinite(kept) && std::abs(kept - computed) <= 1e-12 * (1 + std::abs(computed));
  };
  return same(start.stats.objective, transcription.Objective(start.z.data())) &&
         same(start.stats.ee_speed, transcription.EeSpeed(start.z.data())) &&
         same(start.stats.constraint_violation, transcription.MaxDefect(start.z.data()));
}

ThrowResult PickBestStart(const ThrowTranscription& transcription, std::vector<StartSolution> starts) {
  ThrowResult result;
  result.exact_derivatives = transcription.model().exact_derivatives;
  result.derivatives_note = transcription.model().derivatives_note;
  size_t best = 0;
  for (size_t s = 0; s < starts.size(); ++s) {
    const SolveStats& stats = starts[s].stats;
    result.starts.push_back(stats);
    // successful starts beat failed ones; then the lower objective; a tie keeps the lower index
    const SolveStats& held = starts[best].stats;
    const bool better = s > 0 && ((stats.success && !held.success) ||
                                  (stats.success == held.success && stats.objective < held.objective));
    if (better) best = s;
  }
  if (starts.empty()) return result;
  result.best_start = static_cast<int>(best);
  result.stats = starts[best].stats;
  result.trajectory = transcription.Unpack(starts[best].z.data());
  return result;
}

ThrowResult SolveThrow(const ThrowProblem& problem, const StartStore& store) {
  const ElasticJointModel model = ModelFor(problem);
  ThrowTranscription transcription(problem, model);
  const Eigen::Index z_size = transcription.Pack(RestGuess(transcription, problem.T)).size();
  std::vector<StartSolution> starts;
  for (int s = 0; s < problem.multistart; ++s) {
    std::optional<StartSolution> known = store.load ? store.load(s) : std::nullopt;
    if (known && known->z.size() == z_size) {
      starts.push_back(std::move(*known));
      continue;
    }
    starts.push_back(SolveStart(problem, transcription, s));
    if (store.save) store.save(s, starts.back());
  }
  return PickBestStart(transcription, std::move(starts));
}

StartSolution SolveThrowStart(const ThrowProblem& problem, int s) {
  if (s < 0 || s >= problem.multistart) {
    throw InputError("start " + std::to_string(s) + " is not one of the " + std::to_string(problem.multistart) +
                     " starts (0 to " + std::to_string(problem.multistart - 1) + ")");
  }
  const ElasticJointModel model = ModelFor(problem);
  ThrowTranscription transcription(problem, model);
  return SolveStart(problem, transcription, s);
}

}  // namespace xstiff
