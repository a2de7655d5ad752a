// What one run of any kind hands back: its recording and how it ended. Every run kind (free
// simulation, virtual coupling, optimal control) produces it; lib/run/ dispatches to them and
// turns it into a VariantOutcome with metrics and expectations.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "record/constraint_activity.h"
#include "record/recording.h"

namespace xstiff {

// How a run ended: the one value metrics.json ("status"), the comparison, the batch summary
// and the report are written from (run/variant_outcome.h names it).
enum class RunEnding {
  kOk,            // "ok": ran to its end
  kDiverged,      // "diverged": stopped early, no complete trustworthy motion (non-finite state,
                  // a MuJoCo state reset, energy blow-up)
  kSolverFailed,  // "solver_failed": the optimiser did not succeed; the replay of its point is kept
  kAborted,       // "aborted": a violated limit stopped a virtual-coupling run (libfranka's reflex);
                  // the motion up to then is complete and has metrics
};

struct RunResult {
  Recording recording;
  RunEnding ending = RunEnding::kOk;
  double stop_time = 0;      // s, simulated time reached
  std::string reason;        // why the run stopped early
  std::vector<std::string> warnings;
  // lines for the console only (the solver's wall time, ...), never written: the library prints
  // nothing itself, its callers do
  std::vector<std::string> notes;
  // metrics only a kind of run can compute (solver status, throw speed, tracking error),
  // merged into the run's metrics and checked by the same expectations
  std::map<std::string, double> extra_metrics;
  // metrics whose value is fixed by the model's structure, not measured (metric → why):
  // metrics.json "not_applicable_metrics"; the report shows them as not applicable
  std::map<std::string, std::string> not_applicable;
  // the constraints that acted in MuJoCo (limits, contacts, equalities, friction loss), for the
  // kinds that step it; metrics.json "constraints" (absent: not watched)
  std::optional<std::vector<ConstraintActivity>> constraints;
  // further tables of the run, written beside timeseries.csv as <name>.csv (loop_sweep: the
  // singular-perturbation sweep of a throw with a motor velocity loop, ocp/loop_sweep.h)
  std::map<std::string, Recording> tables;

  // no complete, trustworthy motion: diverged, or the optimiser failed (its CSV is
  // timeseries.diverged.csv and it has no motion metrics)
  bool diverged() const { return ending == RunEnding::kDiverged || ending == RunEnding::kSolverFailed; }
};

}  // namespace xstiff
