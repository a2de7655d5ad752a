// Ipopt solves of the paper's throws, one start each, and the derivatives at one point.
//
// Fig10Start/<variant>/<solver>: one start of the Fig. 10 throw (double pendulum, N = 100,
// T = 1 s, |u| ≤ 2 rad/s, objective speed, seed 1), the problem the issue timed CasADi on.
// Counters: ipopt_s (median OptimizeTNLP wall time over the benchmark's repetitions), casadi_s
// (CasADi 3.6.7 + the same Debian Ipopt 3.11.9/MUMPS, SX, exact Hessian, malloc-tuned, measured
// on this machine kind side by side with xstiff and recorded: 0.238 s coupled, 0.343 s
// uncoupled), x_casadi = casadi_s / ipopt_s (the goal: ≥ 5), and the optimum reached
// (ee_speed, iterations, status, factorisations of the KKT matrix). The `mumps` rows are the
// previous linear solver in the same run. Against the previous main's binary:
// scripts/bench_vs_previous.sh.
//
// ThrowSolve/*: the older rows (objective ‖v‖² and finite differences too), kept under their
// names so that previous binaries can be run side by side. ShoulderStart/*: Fig. 12's problem,
// the best start of each variant. PandaStart/*: a 7-joint throw (models/panda.xml from its
// home keyframe, K = 50·M(q0) or diag(50), N = 100, T = 0.5 s), the issue's ≤ 10 s goal.
//
//   build/bin/xstiff_bench --benchmark_filter='Fig10Start|ShoulderStart|PandaStart' --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "ocp/elastic_dynamics.h"
#include "ocp/kkt_linear_solver.h"
#include "ocp/solve_throw.h"

namespace xstiff {
namespace {

ThrowProblem Fig10(const mjModel* m, bool coupled, ObjectiveKind objective, bool exact,
                   LinearSolverKind solver = LinearSolverKind::kLdlt) {
  ThrowProblem p;
  p.model = m;
  p.q0 = Eigen::VectorXd::Zero(m->nv);
  DataPtr d = MakeData(m);
  p.K = coupled ? Eigen::MatrixXd(50 * MassMatrix(m, d.get(), p.q0))
                : Eigen::MatrixXd(50 * Eigen::MatrixXd::Identity(m->nv, m->nv));
  p.objective = objective;
  p.exact_derivatives = exact;
  p.initial_guess = InitialGuessKind::kRandom;
  p.seed = 1;
  p.linear_solver = solver;
  return p;
}

// Fig. 12's problem (scenarios/fig12_13_shoulder_throw.yaml), start `start` of its multistart
ThrowProblem Fig12(const mjModel* m, bool coupled, int start, LinearSolverKind solver) {
  ThrowProblem p;
  p.model = m;
  p.q0 = Eigen::Vector3d(0, 0, M_PI / 2);
  DataPtr d = MakeData(m);
  p.K = coupled ? Eigen::MatrixXd(75 * MassMatrix(m, d.get(), p.q0))
                : Eigen::MatrixXd(75 * Eigen::MatrixXd::Identity(m->nv, m->nv));
  p.T = 0.75;
  p.initial_guess = InitialGuessKind::kRandom;
  p.seed = 1 + start;
  p.linear_solver = solver;
  return p;
}

void ThrowSolve(benchmark::State& state, bool coupled, ObjectiveKind objective, bool exact) {
  const ModelPtr m = LoadModel(std::string(XSTIFF_SOURCE_DIR) + "/models/double_pendulum.xml");
  const ThrowProblem p = Fig10(m.get(), coupled, objective, exact);
  ThrowResult r;
  for (auto _ : state) r = SolveThrow(p);
  state.counters["iterations"] = r.stats.iterations;
  state.counters["status"] = r.stats.status;
  state.counters["ee_speed"] = r.stats.ee_speed;
  state.counters["factorisations"] = KktLinearSolverCounts().factorisations;
}

BENCHMARK_CAPTURE(ThrowSolve, coupled_speed2_exact, true, ObjectiveKind::kSpeedSquared, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ThrowSolve, coupled_speed2_fd, true, ObjectiveKind::kSpeedSquared, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ThrowSolve, uncoupled_speed2_exact, false, ObjectiveKind::kSpeedSquared, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ThrowSolve, uncoupled_speed2_fd, false, ObjectiveKind::kSpeedSquared, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ThrowSolve, coupled_speed_exact, true, ObjectiveKind::kSpeed, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ThrowSolve, coupled_speed_fd, true, ObjectiveKind::kSpeed, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ThrowSolve, uncoupled_speed_exact, false, ObjectiveKind::kSpeed, true)->Unit(benchmark::kMillisecond);

// median of the solves' own Ipopt wall times
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// solves p once per benchmark iteration; the counters of the last solve, and the median Ipopt time
double TimeSolves(benchmark::State& state, const ThrowProblem& p) {
  ThrowResult r;
  std::vector<double> ipopt_times;
  for (auto _ : state) {
    r = SolveThrow(p);
    ipopt_times.push_back(r.stats.wall_time);
  }
  state.counters["iterations"] = r.stats.iterations;
  state.counters["status"] = r.stats.status;
  state.counters["ee_speed"] = r.stats.ee_speed;
  state.counters["factorisations"] = KktLinearSolverCounts().factorisations;
  state.counters["ipopt_s"] = Median(ipopt_times);
  return Median(ipopt_times);
}

void Fig10Start(benchmark::State& state, bool coupled, LinearSolverKind solver) {
  const ModelPtr m = LoadModel(std::string(XSTIFF_SOURCE_DIR) + "/models/double_pendulum.xml");
  const ThrowProblem p = Fig10(m.get(), coupled, ObjectiveKind::kSpeed, true, solver);
  const double ipopt_s = TimeSolves(state, p);
  const double casadi_s = coupled ? 0.238 : 0.343;  // issue 27, side by side on this machine kind
  state.counters["casadi_s"] = casadi_s;
  state.counters["x_casadi"] = casadi_s / ipopt_s;
}
BENCHMARK_CAPTURE(Fig10Start, coupled_ldlt, true, LinearSolverKind::kLdlt)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Fig10Start, uncoupled_ldlt, false, LinearSolverKind::kLdlt)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Fig10Start, coupled_mumps, true, LinearSolverKind::kMumps)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Fig10Start, uncoupled_mumps, false, LinearSolverKind::kMumps)->Unit(benchmark::kMillisecond);

void PandaStart(benchmark::State& state, bool coupled) {
  const ModelPtr m = LoadModel(std::string(XSTIFF_SOURCE_DIR) + "/models/panda.xml");
  ThrowProblem p;
  p.model = m.get();
  p.q0.resize(7);
  p.q0 << 0, 0, 0, -1.57079, 0, 1.57079, -0.7853;  // the model's `home` keyframe
  DataPtr d = MakeData(m.get());
  p.K = coupled ? Eigen::MatrixXd(50 * MassMatrix(m.get(), d.get(), p.q0))
                : Eigen::MatrixXd(50 * Eigen::MatrixXd::Identity(7, 7));
  p.T = 0.5;
  p.seed = 1;
  TimeSolves(state, p);
}
BENCHMARK_CAPTURE(PandaStart, coupled, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PandaStart, uncoupled, false)->Unit(benchmark::kMillisecond);

void ShoulderStart(benchmark::State& state, bool coupled, int start, LinearSolverKind solver) {
  const ModelPtr m = LoadModel(std::string(XSTIFF_SOURCE_DIR) + "/models/shoulder_arm.xml");
  const ThrowProblem p = Fig12(m.get(), coupled, start, solver);
  TimeSolves(state, p);
}
BENCHMARK_CAPTURE(ShoulderStart, coupled_1_ldlt, true, 1, LinearSolverKind::kLdlt)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ShoulderStart, coupled_1_mumps, true, 1, LinearSolverKind::kMumps)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ShoulderStart, uncoupled_5_ldlt, false, 5, LinearSolverKind::kLdlt)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ShoulderStart, uncoupled_5_mumps, false, 5, LinearSolverKind::kMumps)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace xstiff

namespace xstiff {
namespace {

// one point's derivatives (the double pendulum, or the Panda's 7 joints): exact against differences
void PointDerivatives(benchmark::State& state, const char* model_path, bool exact, bool hessian) {
  const ModelPtr m = LoadModel(std::string(XSTIFF_SOURCE_DIR) + "/" + model_path);
  const int n = m->nv;
  ElasticJointModel model = MakeElasticJointModel(m.get(), 50 * Eigen::MatrixXd::Identity(n, n), "ee");
  model.exact_derivatives = model.exact_derivatives && exact;
  ElasticJointData data = MakeElasticJointData(model);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(3 * n, -0.7, 0.8);
  const Eigen::VectorXd mu = Eigen::VectorXd::LinSpaced(n, -1, 1);
  Eigen::VectorXd a;
  Eigen::MatrixXd A, H;
  for (auto _ : state) {
    if (hessian) {
      AccelerationHessian(model, data, x.data(), mu.data(), H);
    } else {
      AccelerationJacobian(model, data, x.data(), a, A);
    }
    benchmark::ClobberMemory();
  }
}

BENCHMARK_CAPTURE(PointDerivatives, pendulum_jacobian_exact, "models/double_pendulum.xml", true, false);
BENCHMARK_CAPTURE(PointDerivatives, pendulum_jacobian_fd, "models/double_pendulum.xml", false, false);
BENCHMARK_CAPTURE(PointDerivatives, pendulum_hessian, "models/double_pendulum.xml", false, true);
BENCHMARK_CAPTURE(PointDerivatives, panda_jacobian_exact, "models/panda.xml", true, false);
BENCHMARK_CAPTURE(PointDerivatives, panda_jacobian_fd, "models/panda.xml", false, false);
BENCHMARK_CAPTURE(PointDerivatives, panda_hessian, "models/panda.xml", false, true);

}  // namespace
}  // namespace xstiff
