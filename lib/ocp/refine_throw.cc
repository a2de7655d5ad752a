#include "ocp/refine_throw.h"

#include "common/errors.h"
#include "ocp/elastic_dynamics.h"
#include "ocp/solve_throw.h"
#include "ocp/trajectory_rollout.h"

namespace xstiff {

Trajectory InterpolatedTrajectory(const ThrowProblem& problem, const Trajectory& traj, int N_fine) {
  XSTIFF_CHECK(!problem.motor && N_fine >= 1);
  const ElasticJointModel model = MakeElasticJointModel(problem.model, problem.K, problem.site);
  ElasticJointData data = MakeElasticJointData(model);
  const VsaOcp* vsa = problem.vsa ? &*problem.vsa : nullptr;
  const int points = 2 * N_fine + 1;
  Trajectory out;
  out.time.resize(points);
  out.x.resize(points, traj.x.cols());
  out.u.resize(points, traj.u.cols());
  for (int k = 0; k < points; ++k) {
    const double t = problem.T * k / (points - 1);
    out.time[k] = t;
    out.x.row(k) = StateAt(model, data, traj, t, nullptr, vsa).transpose();
    out.u.row(k) = ControlAt(traj, t).transpose();
  }
  return out;
}

ThrowResult RefineThrow(const ThrowProblem& coarse, const ThrowResult& best, int N_fine) {
  ThrowProblem fine = coarse;
  fine.N = N_fine;
  fine.multistart = 1;
  fine.initial_guess = InitialGuessKind::kGiven;
  fine.guess = InterpolatedTrajectory(coarse, best.trajectory, N_fine);
  ThrowResult out = SolveThrow(fine);
  out.starts = best.starts;
  out.best_start = best.best_start;
  return out;
}

}  // namespace xstiff
