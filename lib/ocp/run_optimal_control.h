// A scenario with `optimal_control:` as a run: the throw of Eq. (13)-(14) with the scenario's
// constant K solved by Hermite–Simpson collocation and Ipopt (solve_throw.h), then replayed in
// MuJoCo through the stiffness plugin (mujoco_replay.h). The replay is the recording; solver,
// speed, sequence and energy readings are the extra metrics (throw_metrics.h).
//
// A failed solve is a failed run: RunResult.diverged = true with reason "Ipopt: <status> (...)"
// naming the kept point's iterations, objective and constraint violation,
// and the recording is the replay of the point Ipopt returned. Ipopt's wall time goes to the
// run's console notes only, so outputs stay byte-identical from run to run.
#pragma once

#include "ocp/solve_throw.h"
#include "ocp/throw_problem.h"
#include "scenario/scenario.h"
#include "record/run_result.h"

namespace xstiff {

// The ThrowProblem a scenario describes (model must outlive it: it is m). Throws InputError.
ThrowProblem MakeThrowProblem(const Scenario& s, const mjModel* m, const Eigen::MatrixXd& K);

// The run; its starts are taken from `starts` where it has them and given to it as solved
// (solve_throw.h StartStore).
RunResult RunOptimalControl(const Scenario& s, const StartStore& starts = {});

// Start `start` of the scenario's multistart alone (a batch task, lib/batch); InputError when
// there is no such start. `note`: a console line on how it went (its Ipopt wall time).
StartSolution SolveOptimalControlStart(const Scenario& s, int start, std::string* note = nullptr);

// solve_throw.h StartMatchesProblem for the scenario's problem: a kept start it may be given
bool StartLooksSolved(const Scenario& s, const StartSolution& start);

}  // namespace xstiff
