// What every output records: tool and MuJoCo versions, CPU architecture, the scenario file
// and its hash, the resolved scenario, and the two hashes `batch --resume` keys a run on.
// Nothing time- or host-dependent, so outputs stay byte-identical run after run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "model/mjcf_files.h"
#include "scenario/scenario.h"

namespace xstiff {

nlohmann::ordered_json Provenance(const Scenario& s);
std::string CpuArchitecture();

// provenance.resolved_hash: the resolved scenario (HashHex of ResolvedScenarioYaml).
std::string ResolvedHash(const Scenario& s);

// provenance.inputs_hash: what a run depends on besides its resolved scenario, the tool's
// version and exactly the bytes MuJoCo compiled its model from (scenario_model.h
// PreparedModel::files: the model file, its includes, meshes, textures, height fields and
// skins), each with its name. HashHex of
//   "xstiff <version>\n" then per file "<name>\n<size>\n<bytes>"
// (the model file by its file name, the others by their path from the model's folder). A
// scenario whose interactions replay a file (ReplaySpec) hashes that hash again with each
// replay's name and rows as read, so an edited hand.csv makes its runs stale.
std::string InputsHash(const Scenario& s, const std::string& tool_version = XSTIFF_VERSION);
std::string InputsHash(const std::vector<MjcfFile>& files, const std::string& tool_version = XSTIFF_VERSION);

}  // namespace xstiff
