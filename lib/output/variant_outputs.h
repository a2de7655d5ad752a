// A run's outputs in its own folder (OutputLayout::VariantDir), and reading them back:
//   DIR/<scenario>/<variant>/timeseries.csv   (timeseries.diverged.csv if the run diverged)
//   DIR/<scenario>/<variant>/metrics.json     provenance, status, metrics, expectations
//   DIR/<scenario>/<variant>/scenario.yaml    the resolved scenario
#pragma once

#include <optional>
#include <string>

#include "run/variant_outcome.h"
#include "scenario/scenario.h"

namespace xstiff {

// Writes the three files atomically, metrics.json (the completion marker) last.
void WriteVariantOutputs(const std::string& variant_dir, const VariantOutcome& outcome);

// Identifies a run's resolved scenario: written into metrics.json, compared by --resume.
std::string ResolvedHash(const Scenario& s);

// The outcome recorded in variant_dir/metrics.json if it is complete and was made from the same
// resolved scenario (recording not loaded); nullopt otherwise.
std::optional<VariantOutcome> LoadRecordedOutcome(const std::string& variant_dir, const Scenario& s);

}  // namespace xstiff
