// Scenario → ThrowProblem → Ipopt → MuJoCo replay → RunResult.
#include "ocp/run_optimal_control.h"

#include <cstdio>
#include <optional>
#include <iomanip>
#include <sstream>

#include "common/errors.h"
#include "ocp/loop_sweep.h"
#include "ocp/motor_replay.h"
#include "ocp/refine_throw.h"
#include "ocp/mujoco_replay.h"
#include "ocp/solve_throw.h"
#include "ocp/stiffness_power.h"
#include "ocp/throw_metrics.h"
#include "ocp/vsa_dynamics.h"
#include "scenario/scenario_model.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {

ThrowProblem MakeThrowProblem(const Scenario& s, const mjModel* m, const Eigen::MatrixXd& K) {
  if (!s.optimal_control()) throw InputError(s.name + "/" + s.variant + ": the scenario has no optimal_control section");
  const OptimalControlSpec& spec = *s.optimal_control();
  auto vec = [](const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()).eval(); };
  ThrowProblem p;
  p.model = m;
  p.site = s.record.site;
  p.K = K;
  p.q0 = vec(s.initial.q);
  p.T = spec.T;
  p.N = spec.N;
  p.theta_dot_max = spec.theta_dot_max;
  p.q_min = vec(spec.q_min);
  p.q_max = vec(spec.q_max);
  p.qd_max = vec(spec.link_velocity_max);
  // torque-controlled motors: the problem on the full Eq. (8)-(9) dynamics (motor_dynamics.h)
  if (s.motors && s.motors->control == MotorControl::kTorque) {
    const std::vector<ScalarJoint> joints = ScalarJoints(m);
    bool model_order = s.motors->joints.size() == joints.size();
    for (size_t i = 0; model_order && i < joints.size(); ++i) model_order = s.motors->joints[i] == joints[i].name;
    if (!model_order) throw InputError(s.name + "/" + s.variant + ": a torque-controlled throw needs a motor on every joint, in model order");
    p.motor = MotorOcp{s.motors->inertia, vec(s.motors->torque_limit)};
  }
  // a variable stiffness (issue 30): K(s) = Σ s_j K_j, s(0) the scenario's (vsa_dynamics.h)
  if (std::optional<VsaOcp> v = VsaOfScenario(s, m, K)) {
    // the fit's round-off (≤ 1e-9 relative, the loader's check) must not move θ0: K is K(s0) exactly
    p.K = v->K(v->s0.data());
    p.vsa = std::move(v);
  }
  switch (spec.objective) {
    case OcpObjective::kSpeed: p.objective = ObjectiveKind::kSpeed; break;
    case OcpObjective::kSpeedSquared: p.objective = ObjectiveKind::kSpeedSquared; break;
    case OcpObjective::kDirection: p.objective = ObjectiveKind::kDirection; break;
  }
  p.direction = Eigen::Vector3d(spec.direction[0], spec.direction[1], spec.direction[2]);
  p.hessian = spec.hessian == OcpHessian::kLbfgs ? HessianKind::kLimitedMemory : HessianKind::kFiniteDifference;
  p.linear_solver = spec.linear_solver == OcpLinearSolver::kMumps ? LinearSolverKind::kMumps : LinearSolverKind::kLdlt;
  p.bound_scaling = spec.scaling == OcpScaling::kBounds;
  p.initial_guess = spec.guess == OcpGuess::kRest ? InitialGuessKind::kRest : InitialGuessKind::kRandom;
  p.seed = spec.seed;
  p.multistart = spec.multistart;
  p.tol = spec.tol;
  p.max_iter = spec.max_iter;
  return p;
}

namespace {

// printf into a string, for a console note
template <class... Args>
std::string Printed(const char* format, Args... args) {
  char line[512];
  std::snprintf(line, sizeof line, format, args...);
  return line;
}

// the transcription's model: gravity as the scenario sets it; K from the core builder
BuiltStiffness ConstantStiffnessOnEveryJoint(const Scenario& s, const mjModel* m) {
  BuiltStiffness built = BuildStiffness(m, s.stiffness, s.initial.q);
  if (static_cast<int>(built.joints.size()) != m->nv || !built.law->IsConstant()) {
    throw InputError(s.name + "/" + s.variant + ": optimal control needs a constant K on every joint");
  }
  return built;
}

// A throw whose motors have a velocity loop (Eq. 9, 11): its replay went through the loop; the
// ideal replay (θ̇ = u, Eq. 12) of the same optimum is the reference of its readings and of the
// loop_sweep (ocp/loop_sweep.h), written as loop_sweep.csv with its summary metrics.
void AddLoopReadings(const Scenario& s, const ElasticJointModel& model, const Trajectory& traj,
                     const ReplayOutcome& loop_replay, RunResult& run) {
  Scenario ideal_scenario = s;
  ideal_scenario.motors.reset();
  ideal_scenario.prepared.reset();
  const ReplayOutcome ideal = ReplayThrow(ideal_scenario, model, traj);
  const LoopSweep reference = IdealReference(s, model, ideal);
  const double timestep = s.timestep / LoopSubsteps(s, 0);
  const LoopSweepPoint own = MeasureLoopReplay(s, model, traj, reference, 0, timestep, loop_replay);
  run.extra_metrics["motor_replay_timestep"] = timestep;
  run.extra_metrics["motor_ee_speed_ideal"] = reference.ideal_speed;
  run.extra_metrics["motor_speed_error"] = own.speed_error;
  run.extra_metrics["motor_peak_order_same"] = own.peak_order_same ? 1 : 0;
  run.extra_metrics["motor_theta_lag_max"] = own.theta_lag_max;
  run.extra_metrics["motor_tracking_rms"] = own.tracking_rms;
  run.extra_metrics["motor_tau_peak"] = own.tau_peak;
  if (ideal.diverged) run.warnings.push_back("motors: the ideal replay (θ̇ = u) of the optimum diverged: " + ideal.reason);
  if (s.motors->loop_sweep.empty()) return;
  const LoopSweep sweep = RunLoopSweep(s, model, traj, ideal, s.motors->loop_sweep);
  for (const auto& [name, value] : LoopSweepMetrics(sweep)) run.extra_metrics[name] = value;
  run.tables["loop_sweep"] = LoopSweepTable(sweep);
}

}  // namespace

StartSolution SolveOptimalControlStart(const Scenario& s, int start, std::string* note) {
  const std::shared_ptr<const PreparedModel> m = PreparedModelOf(s);
  const BuiltStiffness built = ConstantStiffnessOnEveryJoint(s, m->get());
  const StartSolution solution = SolveThrowStart(MakeThrowProblem(s, m->get(), built.K_ref), start);
  if (note) {
    *note = Printed("optimal_control %s/%s start %d: %s after %d iterations, ee speed %.4f m/s, Ipopt %.3f s",
                    s.name.c_str(), s.variant.c_str(), start, solution.stats.status_name.c_str(),
                    solution.stats.iterations, solution.stats.ee_speed, solution.stats.wall_time);
  }
  return solution;
}

bool StartLooksSolved(const Scenario& s, const StartSolution& start) {
  const std::shared_ptr<const PreparedModel> m = PreparedModelOf(s);
  const BuiltStiffness built = ConstantStiffnessOnEveryJoint(s, m->get());
  return StartMatchesProblem(MakeThrowProblem(s, m->get(), built.K_ref), start);
}

RunResult RunOptimalControl(const Scenario& s, const StartStore& starts) {
  const std::shared_ptr<const PreparedModel> m = PreparedModelOf(s);  // the replay's too
  const BuiltStiffness built = ConstantStiffnessOnEveryJoint(s, m->get());
  const ThrowProblem problem = MakeThrowProblem(s, m->get(), built.K_ref);
  ThrowResult result = SolveThrow(problem, starts);
  // optimal_control.refine: the best start once more on the finer grid (refine_throw.h)
  const double coarse_speed = result.stats.ee_speed;
  if (s.optimal_control()->refine > 0) result = RefineThrow(problem, result, s.optimal_control()->refine);

  // console only: wall time must never reach the outputs (a start given as solved has none)
  double wall = 0;
  for (const SolveStats& st : result.starts) wall += st.wall_time;
  const std::string note = Printed("optimal_control %s/%s: %s after %d iterations (start %d of %zu), ee speed %.4f m/s, "
                                   "Ipopt %.3f s in this process", s.name.c_str(), s.variant.c_str(),
                                   result.stats.status_name.c_str(), result.stats.iterations, result.best_start,
                                   result.starts.size(), result.stats.ee_speed, wall);

  const ElasticJointModel model = MakeElasticJointModel(m->get(), problem.K, problem.site);
  // torque-controlled motors: the Eq. (8)-(9) replay (motor_replay.h), its motor metrics below
  std::optional<MotorReplayOutcome> motor_replay;
  if (problem.motor) motor_replay = ReplayMotorThrow(s, model, problem, result.trajectory);
  ReplayOutcome replay = motor_replay ? std::move(motor_replay->replay) : ReplayThrow(s, model, result.trajectory);
  std::vector<std::string> joints;
  for (const ScalarJoint& j : built.joints) joints.push_back(j.name);

  RunResult run;
  run.notes.push_back(note);
  run.extra_metrics = ComputeThrowMetrics(problem, result, model, replay, joints);
  if (s.motor_side() && s.motors->control == MotorControl::kVelocityLoop) AddLoopReadings(s, model, result.trajectory, replay, run);
  if (motor_replay) {
    for (const auto& [name, value] : MotorThrowMetrics(*motor_replay)) run.extra_metrics[name] = value;
  }
  if (problem.vsa) {
    for (const auto& [name, value] : VsaThrowMetrics(*problem.vsa, result.trajectory)) run.extra_metrics[name] = value;
  }
  if (s.optimal_control()->refine > 0) run.extra_metrics["ee_speed_coarse"] = coarse_speed;
  run.not_applicable = StructurallyZeroThrowMetrics(problem.K, joints);
  run.recording = std::move(replay.recording);
  run.ending = replay.diverged ? RunEnding::kDiverged : RunEnding::kOk;
  run.reason = replay.reason;
  run.stop_time = replay.stop_time;
  run.warnings = replay.warnings;  // the replay built the same stiffness: its warnings included
  run.constraints = replay.constraints;
  for (size_t k = 0; k < result.starts.size(); ++k) {
    if (result.starts[k].linear_solver_note.empty()) continue;
    run.warnings.push_back("optimal control: start " + std::to_string(k) + ": " + result.starts[k].linear_solver_note);
  }
  if (!result.exact_derivatives) {
    run.warnings.push_back("optimal control: finite-difference derivatives (" + result.derivatives_note +
                           "); Ipopt may stop at 'acceptable' on their noise");
  }
  if (!result.success()) {
    run.ending = RunEnding::kSolverFailed;
    // the status name first (tests and readers match on it), then the point that was kept
    std::ostringstream reason;
    reason << std::setprecision(4) << "Ipopt: " << result.stats.status_name << " (best of " << result.starts.size()
           << " start(s): " << result.stats.iterations << " iterations, objective " << result.stats.objective
           << ", constraint violation " << result.stats.constraint_violation << "; the replay of that point is kept)";
    run.reason = reason.str();
  }
  return run;
}

}  // namespace xstiff
