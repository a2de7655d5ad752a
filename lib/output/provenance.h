// What every output records: tool and MuJoCo versions, CPU architecture, the scenario file
// and its hash, the resolved scenario, and the two hashes `batch --resume` keys a run on.
// Nothing time- or host-dependent, so outputs stay byte-identical run after run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace xstiff {

nlohmann::ordered_json Provenance(const Scenario& s);
std::string CpuArchitecture();

// provenance.resolved_hash: the resolved scenario (HashHex of ResolvedScenarioYaml).
std::string ResolvedHash(const Scenario& s);

// provenance.inputs_hash: what a run depends on besides its resolved scenario, the tool's
// version and the content of the model file and every file it includes (model/model_files.h),
// each with its name; a missing file counts as missing. HashHex of
//   "xstiff <version>\n" then per file "<name>\n<size>\n<bytes>" or "<name>\nmissing\n".
std::string InputsHash(const Scenario& s, const std::string& tool_version = XSTIFF_VERSION);

}  // namespace xstiff
