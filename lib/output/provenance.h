// What every output records: tool and MuJoCo versions, CPU architecture, the scenario file
// and its hash, and the resolved scenario. Nothing time- or host-dependent, so outputs stay
// byte-identical run after run.
#pragma once

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace xstiff {

nlohmann::ordered_json Provenance(const Scenario& s);
std::string CpuArchitecture();

}  // namespace xstiff
