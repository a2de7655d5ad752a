// The default kind: the scenario's model stepping freely with its stiffness (sim/free_run.h).
#include "run/run_kinds.h"
#include "sim/free_run.h"

namespace xstiff {
namespace {

RunResult Run(const Scenario& s, const PartStore&) { return RunFreeSimulation(s); }
double Steps(const Scenario& s) { return s.duration / s.timestep; }  // simulations by steps

}  // namespace

RunKind FreeSimulationKind() { return {"free_simulation", "", Run, Steps, false, {}}; }

}  // namespace xstiff
