// The free-simulation run kind: the model stepping under its stiffness law from the scenario's
// initial state, sampled at record.rate, stopped early by a divergence (non-finite state,
// MuJoCo's bad-qacc warning, energy blow-up; scenario.h DivergenceSpec).
#pragma once

#include "record/run_result.h"
#include "scenario/scenario.h"

namespace xstiff {

RunResult RunFreeSimulation(const Scenario& s);

}  // namespace xstiff
