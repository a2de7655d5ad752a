// The tasks of a batch, planned before any runs: each run whole, or, for a run made of parts
// (run/run_kinds.h RunParts) that would alone set the batch's wall time, its parts spread over
// tasks of their own (the last task to finish finishes the run); the longest tasks first.
// Pure: what each run costs and is made of in, tasks out (tests/unit/batch/batch_plan_test.cc).
#pragma once

#include <cstddef>
#include <vector>

namespace xstiff {

// What the plan needs of one run of the run list.
struct PlannedRun {
  double cost = 0;        // RunKind::cost
  bool solver = false;    // a worker-process kind (RunKind::child_process): scheduled first
  int parts = 0;          // RunKind::PartCount
  bool in_worker = false; // runs in a worker process (a solver kind with more than one job)
  int share = -1;         // ≥ 0: only this part, a shard's share (RunRef::part)
};

struct BatchTask {
  std::size_t run = 0;
  std::vector<int> parts;  // the parts this task solves; empty: the whole run
  bool solver = false;
  double cost = 0;         // for longest-first scheduling within solver and other tasks
  bool share = false;      // a shard's share of a run's parts: `merge` finishes the run
};

// Whether each run's parts become tasks of their own: a run in a worker process, made of more
// than one part, that alone is more than one job's share of the batch's solver work (cost
// summed over the solver runs, over the jobs), so that as one task it would set the batch's
// wall time; smaller runs are balanced by the others at no cost in worker processes. A single
// throw is split; two equal throws on two jobs are not (measured: fig12_13's two shoulder
// variants took 21 s as two tasks, 27 s with each split in two, the halves of a run being
// unequal); nor are the paper batch's throws (the biggest, a shoulder variant, is a seventh of
// their work).
std::vector<bool> SplitRuns(const std::vector<PlannedRun>& runs, int jobs);

// How many tasks a split run's `parts` go into with `jobs` workers: one per worker (at most one
// per part). A worker process costs 0.1-0.2 s to start and load its scenario file here
// (`xstiff worker` of fig10_11, fig12_13 and the λ × T sweep; 0.5-0.7 s with the machine
// loaded), against 0.2-0.4 s for one start of the double-pendulum throw, so a task per part
// would spend about as much on processes as on solving; one per worker keeps every worker on
// the run's parts, and the other runs balance the rest.
int PartTasks(int parts, int jobs);

// The tasks, longest first (solver tasks before the rest; a split run's cost divided among its
// tasks), rows of the run list untouched. `skip[i]`: run i has no task (resumed). A split run's
// part k goes to its task k mod PartTasks, so the expensive and cheap parts of a seed range mix.
std::vector<BatchTask> PlanTasks(const std::vector<PlannedRun>& runs, const std::vector<bool>& split,
                                 const std::vector<bool>& skip, int jobs);

}  // namespace xstiff
