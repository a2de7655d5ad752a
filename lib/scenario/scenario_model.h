// The model as a scenario configures it: loaded from its MJCF, then timestep, integrator,
// gravity and damping applied. Used by the loader (to validate) and by the simulation.
#pragma once

#include "model/model.h"
#include "scenario/scenario.h"

namespace xstiff {

ModelPtr PrepareModel(const Scenario& s);

}  // namespace xstiff
