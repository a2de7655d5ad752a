// The `motors:` key of a scenario (docs/scenarios.md, "Motors"): Spong's motor side of the
// elastic joints (motors_spec.h). Strict like the rest of the loader: a negative, asymmetric or
// indefinite B, a K_P ≤ 0, a motor on a joint the stiffness law does not act on, or a motor
// section on a run kind without joint springs fails with file:line:col.
#pragma once

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// Fills s.motors from doc["motors"] (absent: none). Call after the stiffness law and the run
// kind are parsed. label: the " (variant x)" suffix of the key paths.
// names: the model's joints (the law's when stiffness.joints is empty).
void ParseMotorsSection(const YamlReader& r, const YAML::Node& doc, const std::string& label, const mjModel* m,
                        const std::vector<std::string>& names, Scenario& s);

// Writes the resolved `motors` key into an open YAML map (nothing without the section).
void WriteMotorsSection(YAML::Emitter& out, const Scenario& s);

}  // namespace xstiff
