// The model as a scenario configures it: loaded from its MJCF, then timestep, integrator,
// gravity and damping applied. Used by the loader (to validate) and by the simulation.
#pragma once

#include <vector>

#include "model/model.h"
#include "scenario/scenario.h"

namespace xstiff {

ModelPtr PrepareModel(const Scenario& s);
// Sets dof_damping of every scalar joint: one value for all, or one per joint (else InputError).
void ApplyDamping(mjModel* m, const std::vector<double>& damping);

}  // namespace xstiff
