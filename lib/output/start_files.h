// The solved starts of an optimal-control run, one file each in the run's folder,
//   DIR/<scenario>/<variant>/starts/start_<s>.json
// so that a batch can solve the starts of one run as separate tasks, in other processes or on
// other shards, and pick the best afterwards (lib/batch, "starts as tasks"). A file holds the
// start's Ipopt stats and the point it returned, with the two provenance hashes of the run
// (provenance.h: resolved scenario; model files and tool version), and no wall time, so it is
// byte-identical whoever solved it. The numbers round-trip exactly (nlohmann::json writes the
// shortest text that reads back to the same double).
#pragma once

#include <optional>
#include <string>

#include "ocp/solve_throw.h"
#include "output/output_layout.h"
#include "scenario/scenario.h"

namespace xstiff {

std::string StartFile(const VariantFolder& folder, int start);

void WriteStartFile(const VariantFolder& folder, const Scenario& s, int start, const StartSolution& solution);

// Nothing when the file is missing, unreadable or malformed, or was made for another resolved
// scenario, other model files or another tool version: the start is then solved again.
std::optional<StartSolution> ReadStartFile(const VariantFolder& folder, const Scenario& s, int start);

// A StartStore over the folder: every start solved is saved; starts are loaded only when
// `reuse` (a resumed batch, or the last task of a run whose starts this batch solved).
StartStore StartFileStore(const VariantFolder& folder, const Scenario& s, bool reuse);

// Removes the folder's starts/ (before a run that solves them all again).
void RemoveStartFiles(const VariantFolder& folder);

}  // namespace xstiff
