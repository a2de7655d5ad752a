// Runs a scenario file's variants and writes their outputs:
//   DIR/<scenario>/<variant>/timeseries.csv   (timeseries.diverged.csv if the run diverged)
//   DIR/<scenario>/<variant>/metrics.json     provenance, status, metrics, expectations
//   DIR/<scenario>/<variant>/scenario.yaml    the resolved scenario
//   DIR/<scenario>/comparison.json, comparison.md   metric × variant with expectations
#pragma once

#include <string>
#include <vector>

#include "metrics/run_metrics.h"
#include "report/expectations.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace xstiff {

struct VariantOutcome {
  Scenario scenario;
  RunResult run;
  MetricValues metrics;
  std::vector<ExpectationResult> checks;
  double wall_seconds = 0;  // console only: never written, outputs stay byte-identical

  bool passed() const;
};

VariantOutcome RunVariant(const Scenario& s);

// metrics.json's "status": "ok", "diverged", or "solver_failed" (Ipopt did not succeed).
const char* RunStatusText(const RunResult& run);

void WriteVariantOutputs(const std::string& variant_dir, const VariantOutcome& outcome);
void WriteComparison(const std::string& scenario_dir, const ScenarioFile& file,
                     const std::vector<VariantOutcome>& outcomes);

// A plain-text table of the comparison for the terminal.
std::string ComparisonTable(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes);

}  // namespace xstiff
