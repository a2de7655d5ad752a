// One run of a scenario variant and what it came to: the run (recording, how it ended), its
// metrics (every run's, plus the kind's own) and its expectations checked. The one mapping from
// an outcome to its status lives here too, for metrics.json, the comparison and the batch summary.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "metrics/run_metrics.h"
#include "record/run_result.h"
#include "run/expectations.h"
#include "run/metric_windows.h"
#include "run/run_kinds.h"
#include "scenario/scenario.h"

namespace xstiff {

struct VariantOutcome {
  Scenario scenario;
  RunResult run;
  MetricValues metrics;
  // what of the model's own settings stays on (scenario_model.h ModelSettingsLeftOn), metrics.json "model_settings"
  std::vector<std::string> model_settings;
  std::vector<ExpectationResult> checks;
  // metrics the run cannot vouch for (metrics/frequency_resolution.h), metrics.json
  // "undecidable_metrics"; an expectation on one does not pass
  std::vector<std::string> undecidable;
  // the window each metric is computed over (run/metric_windows.h), metrics.json "metric_windows"
  std::vector<MetricWindow> windows;
  double wall_seconds = 0;  // console only: never written, outputs stay byte-identical

  bool passed() const;
};

// `parts`: the run's parts already solved, and where those it solves are kept (run_kinds.h)
VariantOutcome RunVariant(const Scenario& s, const PartStore& parts = {});

// The outcome of a run already made (RunVariant's second half): metrics, model settings,
// expectations. `xstiff view --record` writes a hand-guided trial through it.
VariantOutcome OutcomeOfRun(const Scenario& s, RunResult run);

// The model settings left on in each run of the files, once per distinct list, as lines for the
// console ("" when every model starts clean); `run` and `check` print it on stderr.
std::string ModelSettingsNotice(const std::vector<ScenarioFile>& files);

// How a run of a batch ended. passed/failed/diverged/solver_failed come from an outcome
// (StatusOf); error (an exception), skipped (resumed) and not run from the batch.
// aborted: a virtual-coupling run stopped by a violated limit (its reason says which).
enum class RunStatus { kPassed, kFailed, kDiverged, kSolverFailed, kAborted, kError, kSkipped, kNotRun };

// "passed", "failed", "diverged", "solver_failed", "aborted", "error", "skipped", "not run"
const char* RunStatusName(RunStatus status);

RunStatus StatusOf(const VariantOutcome& o);

// What went wrong, for the summary: the solver's reason, "t = T s: <reason>" for a divergence,
// or the failed expectations; "" for a passed run.
std::string StatusDetail(const VariantOutcome& o);

// metrics.json's "status": how the run itself ended (record/run_result.h RunEnding), "ok",
// "diverged", "solver_failed" (Ipopt did not succeed) or "aborted" (a limit stopped a
// virtual-coupling run); expectations are reported apart from it.
const char* RunEndingName(RunEnding ending);
const char* RunStatusText(const RunResult& run);  // RunEndingName(run.ending)

// The inverse of RunEndingName, for an outcome read back from metrics.json; nothing for any
// other text (the file is then not one this version wrote).
std::optional<RunEnding> RunEndingNamed(const std::string& name);

// true when the run's reason is part of its outcome (every ending but ok)
bool HasReason(const RunResult& run);

}  // namespace xstiff
