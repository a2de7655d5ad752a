// The registry of run kinds, one entry per alternative of Scenario::kind (scenario.h,
// RunKindSpec), in the same order. An entry says how the kind runs, which metrics it reports
// besides those of every run, what it costs for longest-first scheduling, and whether a batch
// with more than one job runs it in a child process. Adding a kind: its folder with a run
// function, its spec in RunKindSpec and its section parser in scenario/, and one line here
// (docs/architecture.md counts the files).
#pragma once

#include <string>
#include <vector>

#include "ocp/solve_throw.h"
#include "record/run_result.h"
#include "scenario/scenario.h"

namespace xstiff {

// What a run is given besides its scenario.
struct RunInputs {
  // optimal control: the starts already solved, and where a start just solved is kept
  // (ocp/solve_throw.h); empty: every start solved, none kept
  StartStore starts;
};

struct RunKind {
  const char* name;     // "free_simulation", "optimal_control", "virtual_coupling"
  const char* section;  // the scenario key that selects it; "" for the default kind
  RunResult (*run)(const Scenario& s, const RunInputs& inputs);
  // relative cost for scheduling the longest runs first, comparable between runs of one kind
  // (only the order matters; a batch starts the child-process kinds first)
  double (*cost)(const Scenario& s);
  // true: a batch with more than one job runs it in an `xstiff worker` process (the solver it
  // uses is not thread-safe, lib/batch/child_run.h)
  bool child_process;
  // How many independent solver starts the run is made of (a batch may solve them as separate
  // tasks, then the run with all of them given), 0 when it is not made of starts; and one
  // start solved alone (nullptr when starts() is always 0).
  int (*starts)(const Scenario& s);
  StartSolution (*solve_start)(const Scenario& s, int start);
};

// Every kind, indexed like RunKindSpec's alternatives.
const std::vector<RunKind>& RunKinds();

const RunKind& KindOf(const Scenario& s);

// Runs the scenario as its kind says. Throws InputError/RunError as the kind does.
RunResult RunScenario(const Scenario& s, const RunInputs& inputs = {});

}  // namespace xstiff
