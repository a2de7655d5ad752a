// The registry of run kinds, one entry per alternative of Scenario::kind (scenario.h,
// RunKindSpec), in the same order, and the interface every kind gives the batch: how it runs,
// what it costs for longest-first scheduling, whether a batch with more than one job runs it
// in a worker process, and whether it is made of parts (work units) solved apart.
//
// A part is the batch's unit of work below a run (a throw's solver starts): the batch
// schedules, shards, resumes and merges parts without knowing what they are. A part's result is
// a JSON object the kind writes and reads back (numbers round-trip exactly); output/part_files.h
// keeps it in the run's folder, a worker process solves it, and the run, given all its parts,
// finishes from them. Each kind's entry is in run/<kind>_kind.cc; adding a kind is its folder
// in lib/, its entry file here and one line in run_kinds.cc (docs/architecture.md).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "record/run_result.h"
#include "scenario/scenario.h"

namespace xstiff {

// What a part of a run hands back: a JSON object of the kind's own making.
using PartResult = nlohmann::ordered_json;

// Where a run's parts come from and go. `load(k)`: part k already solved (elsewhere, or by an
// earlier run of the same inputs), or nothing; `save(k, result)`: part k just solved.
// Either may be empty: every part is then solved, none kept.
struct PartStore {
  std::function<std::optional<PartResult>(int part)> load;
  std::function<void(int part, const PartResult& result)> save;
};

// One part solved alone, and a line for the console (never written to an output).
struct SolvedPart {
  PartResult result;
  std::string note;
};

// A run made of independent parts, then finished by the run itself given all of them.
struct RunParts {
  const char* name = "";                     // "start": kept as starts/start_<k>.json, "start k of n"
  int (*count)(const Scenario& s) = nullptr;  // how many; ≤ 1: the run is one unit
  SolvedPart (*solve)(const Scenario& s, int part) = nullptr;
  // a kept result the run may be given: of the run's shape, finite, within its bounds (a
  // tampered or corrupt file is solved again, not trusted)
  bool (*plausible)(const Scenario& s, const PartResult& result) = nullptr;
};

struct RunKind {
  const char* name;     // "free_simulation", "optimal_control", "virtual_coupling"
  const char* section;  // the scenario key that selects it; "" for the default kind
  // the run, its parts taken from `parts` where it has them (a kind without parts ignores it)
  RunResult (*run)(const Scenario& s, const PartStore& parts);
  // relative cost for scheduling the longest runs first, comparable between runs of one kind
  // (only the order matters; a batch starts the worker-process kinds first)
  double (*cost)(const Scenario& s);
  // true: a batch with more than one job runs it in an `xstiff worker` process (the solver it
  // uses is not thread-safe, lib/batch/child_run.h)
  bool child_process;
  RunParts parts;  // count == nullptr: not made of parts

  // the run's parts, 0 when it is not made of parts
  int PartCount(const Scenario& s) const { return parts.count ? parts.count(s) : 0; }
};

// Every kind, indexed like RunKindSpec's alternatives.
const std::vector<RunKind>& RunKinds();

const RunKind& KindOf(const Scenario& s);

// Runs the scenario as its kind says. Throws InputError/RunError as the kind does.
RunResult RunScenario(const Scenario& s, const PartStore& parts = {});

// The entries, one file each (run/<kind>_kind.cc).
RunKind FreeSimulationKind();
RunKind OptimalControlKind();
RunKind VirtualCouplingKind();

}  // namespace xstiff
