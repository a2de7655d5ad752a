// The `optimal_control:` section of a scenario (keys in docs/scenarios.md): parsed with the
// loader's YamlReader, so every error carries file:line:col, and checked against the rest of
// the variant — the transcription of Eq. (12) needs a constant K on every joint, no damping,
// no bias cancellation, a start at rest, and a final time T that the replay reaches in whole
// timesteps.
#pragma once

#include <yaml-cpp/yaml.h>

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// Fills s.optimal_control from `node` and sets s.duration = T (the replay over [0, T] is the
// run). `label` is the loader's " (variant x)" suffix for key paths; `joints` the model's
// joint names. Throws InputError "file:line:col: optimal_control.key: what was expected".
void ParseOptimalControl(const YamlReader& r, const YAML::Node& node, const std::string& label,
                         const mjModel* m, const std::vector<std::string>& joints, Scenario& s);

// The section as YAML (every default written out), for the resolved scenario.
void WriteOptimalControl(YAML::Emitter& out, const OptimalControlSpec& spec);

}  // namespace xstiff
