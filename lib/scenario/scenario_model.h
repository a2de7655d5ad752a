// The model as a scenario configures it: loaded from its MJCF, then timestep, integrator,
// gravity and damping applied. Used by the loader (to validate) and by the simulation.
//
// A model used as a testbed starts clean (docs/scenarios.md, "The model's own settings"): the
// scenario's stiffness law is the only joint force unless the scenario says otherwise.
//   - the model's actuators exert no force (gain and bias zeroed) unless `model_actuators: keep`;
//   - its joint damping and frictionloss are zeroed unless `damping: model` (or set per joint);
//   - its joint springs (jnt_stiffness) are zeroed always: the stiffness law replaces them.
// Armature stays: it is part of the inertia M(q) the law is written against.
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "scenario/scenario.h"

namespace xstiff {

ModelPtr PrepareModel(const Scenario& s);
// Sets dof_damping of every scalar joint: one value for all, or one per joint (else InputError).
void ApplyDamping(mjModel* m, const std::vector<double>& damping);

// Actuator i exerts no force: force = gain·ctrl + bias0 + bias1·length + bias2·velocity, all zeroed.
void SilenceActuator(mjModel* m, int i);

// What of the model's own joint and actuator settings stays on in the prepared model, one line
// each ("damping: shoulder_pan 200 N·m·s/rad", "actuator: act1 (position servo kept)",
// "armature: j1 0.1 kg·m²"), for metrics.json ("model_settings") and the console. Empty for a
// model that adds nothing to the stiffness law.
std::vector<std::string> ModelSettingsLeftOn(const Scenario& s, const mjModel* m);

}  // namespace xstiff
