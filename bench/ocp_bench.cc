// One Ipopt solve of the Fig. 10 throw (double pendulum, N = 100, T = 1 s, |u| ≤ 2 rad/s,
// one random start, seed 1), with exact derivatives (ocp/exact_derivatives.h) against the
// finite differences on MuJoCo, measured in the same run. Counters: iterations, Ipopt status
// (0 = Solve_Succeeded, 1 = acceptable) and the speed reached. The CasADi + Ipopt reference
// of issue 14 (this machine kind, malloc-tuned: 0.249 s coupled, 0.341 s uncoupled) is not
// run here; docs/optimal_control.md divides by it.
//
//   build/bin/xstiff_bench --benchmark_filter=ThrowSolve --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <string>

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

void ShoulderStart(benchmark::State& state, bool coupled, int start, LinearSolverKind solver) {
  const ModelPtr m = LoadModel(std::string(XSTIFF_SOURCE_DIR) + "/models/shoulder_arm.xml");
  const ThrowProblem p = Fig12(m.get(), coupled, start, solver);
  ThrowResult r;
  for (auto _ : state) r = SolveThrow(p);
  state.counters["iterations"] = r.stats.iterations;
  state.counters["status"] = r.stats.status;
  state.counters["ee_speed"] = r.stats.ee_speed;
  state.counters["factorisations"] = KktLinearSolverCounts().factorisations;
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
