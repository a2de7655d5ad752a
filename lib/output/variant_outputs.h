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

// Writes the three files atomically, metrics.json last (the run's completion marker,
// completion_marker.h, is written after its figures by run_outputs.h RunWriteDraw).
void WriteVariantOutputs(const VariantFolder& folder, const VariantOutcome& outcome);

// The outcome recorded in the folder's metrics.json if it is complete (metrics.json and the time
// series it names exist, and the completion marker holds for every file of the run,
// completion_marker.h) and not stale: made from the same resolved scenario, the same model
// files and the same tool version (provenance.resolved_hash and inputs_hash, provenance.h).
// Recording not loaded; nullopt otherwise. `batch --resume`, `merge`, `report` and the read-back
// of a worker process all go through it.
std::optional<VariantOutcome> LoadRecordedOutcome(const VariantFolder& folder, const Scenario& s);

// The scenario files the runs under `out` were made from (each DIR/<scenario>/<variant>/
// metrics.json's provenance.scenario_file), distinct and sorted; `report` without --scenarios
// reads these. Unreadable or foreign metrics.json files are skipped.
std::vector<std::string> RecordedScenarioFiles(const OutputLayout& out);

}  // namespace xstiff
