// The solved parts of a run (run/run_kinds.h RunParts: a throw's solver starts), one file each
// in the run's folder,
//   DIR/<scenario>/<variant>/<part>s/<part>_<k>.json        (starts/start_3.json)
// so that a batch can solve the parts of one run as separate tasks, in other processes or on
// other shards, and the run finish from all of them (lib/batch, "parts as tasks"). A file holds
// the run's two provenance hashes (provenance.h: resolved scenario; model files and tool
// version), the part's index under the part's name, then the kind's own keys, and no wall time,
// so it is byte-identical whoever solved it. Numbers round-trip exactly (nlohmann::json writes
// the shortest text that reads back to the same double).
#pragma once

#include <optional>
#include <string>

#include "output/output_layout.h"
#include "run/run_kinds.h"
#include "scenario/scenario.h"

namespace xstiff {

// the folder of the run's parts, and part k's file in it
std::string PartFolder(const VariantFolder& folder, const Scenario& s);
std::string PartFile(const VariantFolder& folder, const Scenario& s, int part);

void WritePartFile(const VariantFolder& folder, const Scenario& s, int part, const PartResult& result);

// Nothing when the file is missing, unreadable (a FIFO, a device, too large) or malformed, was
// made for another resolved scenario, other model files or another tool version, or holds a
// result the kind finds implausible (RunParts::plausible): the part is then solved again.
std::optional<PartResult> ReadPartFile(const VariantFolder& folder, const Scenario& s, int part);

// A PartStore over the folder: every part solved is saved; parts are loaded only when `reuse`
// (a resumed batch, or the task that finishes a run whose parts this batch solved).
PartStore PartFileStore(const VariantFolder& folder, const Scenario& s, bool reuse);

// Removes the run's part folder (before a run that solves every part again).
void RemovePartFiles(const VariantFolder& folder, const Scenario& s);

}  // namespace xstiff
