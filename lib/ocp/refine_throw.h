// A throw's optimum solved once more on a finer grid (`optimal_control.refine`, issue 30): the
// multistart's best, interpolated by its own collocation (the Hermite–Simpson cubic of x, the
// quadratic of u: trajectory_rollout.h) onto N_fine intervals, is the given guess of one Ipopt
// run at N_fine. An optimum whose control switches faster than the N-grid carries (a fast
// uncoupled VSA's stiffness, docs/optimal_control.md) is then judged on the finer transcription.
// One run from one guess: as deterministic as a start, whatever process solves it.
#pragma once

#include "ocp/throw_problem.h"

namespace xstiff {

// `coarse`: the problem `best` solved (ideal motors; problem.motor unset). The result's stats and
// trajectory are the refined solve's; its starts and best_start are best's (the multistart's).
ThrowResult RefineThrow(const ThrowProblem& coarse, const ThrowResult& best, int N_fine);

// the collocated trajectory `traj` on the grid of N_fine intervals over [0, T], by its interpolant
Trajectory InterpolatedTrajectory(const ThrowProblem& problem, const Trajectory& traj, int N_fine);

}  // namespace xstiff
