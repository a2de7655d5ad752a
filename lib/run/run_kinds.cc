#include "run/run_kinds.h"

#include "common/errors.h"
#include "ocp/run_optimal_control.h"
#include "sim/free_run.h"
#include "virtual/virtual_coupling_run.h"

namespace xstiff {
namespace {

// simulations by steps
double Steps(const Scenario& s) { return s.duration / s.timestep; }

// By multistart × N × joints³: the Hessian of each interval's block grows about cubically
// (measured 22 s for the 3-joint shoulder against 4 s for the double pendulum at the same
// multistart × N). A batch starts these before any simulation (RunKind::child_process).
double SolveCost(const Scenario& s) {
  const OptimalControlSpec& oc = *s.optimal_control();
  const double joints = static_cast<double>(s.initial.q.size());
  return oc.multistart * oc.N * joints * joints * joints;
}

int NoStarts(const Scenario&) { return 0; }
int Multistart(const Scenario& s) { return s.optimal_control()->multistart; }

RunResult FreeSimulation(const Scenario& s, const RunInputs&) { return RunFreeSimulation(s); }
RunResult OptimalControl(const Scenario& s, const RunInputs& inputs) { return RunOptimalControl(s, inputs.starts); }
RunResult VirtualCoupling(const Scenario& s, const RunInputs&) { return RunVirtualCoupling(s); }

}  // namespace

const std::vector<RunKind>& RunKinds() {
  static const std::vector<RunKind> kinds = {
      {"free_simulation", "", FreeSimulation, Steps, false, NoStarts, nullptr},
      {"optimal_control", "optimal_control", OptimalControl, SolveCost, true, Multistart, SolveOptimalControlStart},
      {"virtual_coupling", "virtual", VirtualCoupling, Steps, false, NoStarts, nullptr},
  };
  static_assert(std::variant_size_v<RunKindSpec> == 3, "one RunKinds() entry per RunKindSpec alternative");
  return kinds;
}

const RunKind& KindOf(const Scenario& s) {
  XSTIFF_CHECK(s.kind.index() < RunKinds().size());
  return RunKinds()[s.kind.index()];
}

RunResult RunScenario(const Scenario& s, const RunInputs& inputs) { return KindOf(s).run(s, inputs); }

}  // namespace xstiff
