// A run's outputs in its own folder (output_layout.h), and reading them back:
//   DIR/<scenario>/<variant>/timeseries.csv   (timeseries.diverged.csv if the run diverged)
//   DIR/<scenario>/<variant>/metrics.json     provenance, status, metrics, expectations
//   DIR/<scenario>/<variant>/scenario.yaml    the resolved scenario
#pragma once

#include <optional>
#include <string>

#include "output/output_layout.h"
#include "run/variant_outcome.h"
#include "scenario/scenario.h"

namespace xstiff {

// Writes the three files atomically, metrics.json (the completion marker) last.
void WriteVariantOutputs(const VariantFolder& folder, const VariantOutcome& outcome);

// Identifies a run's resolved scenario: written into metrics.json, compared by --resume.
std::string ResolvedHash(const Scenario& s);

// The outcome recorded in the folder's metrics.json if it is complete (metrics.json and the time
// series it names exist) and was made from the same resolved scenario (recording not loaded);
// nullopt otherwise.
std::optional<VariantOutcome> LoadRecordedOutcome(const VariantFolder& folder, const Scenario& s);

}  // namespace xstiff
