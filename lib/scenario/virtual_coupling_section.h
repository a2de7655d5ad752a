// The scenario keys of a virtual-coupling run (docs/scenarios.md, "Virtual coupling"):
// `robot:` (robot_spec.h), `virtual:` (virtual_spec.h), `interactions:` (interaction_spec.h).
// Strict like the rest of the loader: unknown keys and bad values fail with file:line:col.
#pragma once

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// Fills s.virtual_coupling when `virtual:` is present (and rejects `robot:`/`interactions:`
// without it). Call after the core keys are parsed: it checks them for such a run (Euler,
// starting at rest, active joints = stiffness.joints, default [joint1, joint2, joint4]).
// label: the " (variant x)" suffix of the key paths; dir: the folder a replay file's name
// resolves from ("" = the working folder).
void ParseVirtualCoupling(const YamlReader& r, const YAML::Node& doc, const std::string& label, const mjModel* m,
                          const std::vector<std::string>& names, const std::string& dir, Scenario& s);

// Writes `robot`, `virtual` and `interactions` keys (resolved) into an open YAML map.
void WriteVirtualCoupling(YAML::Emitter& out, const VirtualCouplingSpec& vc);

}  // namespace xstiff
