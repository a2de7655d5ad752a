// The `stiffness:` section of a scenario (docs/stiffness.md): the keys every law shares and the
// law's own parameters, read and written by walking the parameter struct of its registry entry
// (stiffness/law_params.h), so the resolved scenario holds every parameter the loader read.
#pragma once

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// Fills s.stiffness from `node`, or from the model's <custom> fields when there is no node,
// builds it once (a bad K fails at load, located), and sets s.metrics.omega_nominal from the
// law when it is still 0. Call after `initial:` (q_ref defaults to the initial q). label: the
// " (variant x)" suffix of the key paths; names: the model's joint names; resolved: the file is
// a resolved scenario (an empty joints list is then the default written out); default_joints:
// the joints the law acts on when stiffness.joints is not given (all, or the scenario's
// `joints:`; a stiffness.joints that differs from a `joints:` subset is refused).
void ParseStiffness(const YamlReader& r, const YAML::Node& node, const std::string& label, const mjModel* m,
                    const std::vector<std::string>& names, bool resolved,
                    const std::vector<std::string>& default_joints, Scenario& s);

// Writes the resolved `stiffness` key into an open YAML map: the shared keys, then the law's
// parameters in the order its struct lists them.
void WriteStiffness(YAML::Emitter& out, const StiffnessSpec& spec);

}  // namespace xstiff
