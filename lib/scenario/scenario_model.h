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

#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "scenario/scenario.h"

namespace xstiff {

// The model as the scenario configures it, compiled from `files` (CompileModelFile's) when
// given, else from its files read now; a copy the caller may change (the loader applies the
// damping after checking it).
ModelPtr PrepareModel(const Scenario& s);

// The model of one run, prepared once and read-only from then on (every consumer of the run
// takes it: the run, a throw's replay, the metrics, the figures), with the bytes it was
// compiled from (`--resume` hashes exactly these). A throw's model has a motor actuator per
// joint besides (MotorActuatorName: an integrator, its activation θ with θ̇ = u, Eq. 12;
// zero gain, so it exerts no force: the springs carry the motor's position to the links).
// With a motor side (`motors:` with inertia, Eq. 9) every motor joint has two "user"
// activations instead, θ and θ̇, for free runs and throws alike (stiffness/motor_side.h).
struct PreparedModel {
  std::shared_ptr<const mjModel> model;
  std::vector<MjcfFile> files;  // the model file first, then every file it brings in
  std::string key;              // PreparationKey of the scenario it was prepared for
  const mjModel* get() const { return model.get(); }
};

// Reads the model's files once and prepares the run's model from them.
std::shared_ptr<const PreparedModel> PrepareRunModel(const Scenario& s);

// s.prepared (the loader's) when it was prepared for the scenario as it is now, else
// PrepareRunModel(s): a scenario changed after loading never runs on a stale model.
std::shared_ptr<const PreparedModel> PreparedModelOf(const Scenario& s);

// What of a scenario its prepared model depends on: the model path, options, damping,
// actuators, and whether it is a throw (motors); equal keys give equal models from equal files.
std::string PreparationKey(const Scenario& s);

// "xstiff_motor:<joint>": the motor actuator of a throw's joint (PreparedModel), its activation θ.
std::string MotorActuatorName(const std::string& joint);
// "xstiff_motor_rate:<joint>": with a motor side (`motors:`, Eq. 9), the actuator whose
// activation is θ̇ and whose ctrl is the motor's command (τ, or θ̇_d of the velocity loop).
std::string MotorRateActuatorName(const std::string& joint);
// "xstiff_motor_work": the activation that integrates the motors' work ∫θ̇ᵀτ dt (motor_side.h).
inline constexpr const char* kMotorWorkActuatorName = "xstiff_motor_work";
// The motor side's slots in a prepared model with one (Scenario::motor_side), per joint.
MotorSlots FindMotorSlots(const mjModel* m, const std::vector<std::string>& joints);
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
