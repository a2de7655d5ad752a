#include "run/run_kinds.h"

#include "common/errors.h"
#include "ocp/run_optimal_control.h"
#include "sim/free_run.h"
#include "virtual/virtual_coupling_run.h"

namespace xstiff {
namespace {

// simulations by steps
double Steps(const Scenario& s) { return s.duration / s.timestep; }

// Optimal control before any simulation, then by multistart × N × joints³: the
// finite-difference Hessian of each interval's block grows about cubically (measured 22 s for
// the 3-joint shoulder against 4 s for the double pendulum at the same multistart × N).
double SolveCost(const Scenario& s) {
  const OptimalControlSpec& oc = *s.optimal_control();
  const double joints = static_cast<double>(s.initial.q.size());
  return 1e12 + oc.multistart * oc.N * joints * joints * joints;
}

}  // namespace

const std::vector<RunKind>& RunKinds() {
  static const std::vector<RunKind> kinds = {
      {"free_simulation", "", RunFreeSimulation, Steps, false},
      {"optimal_control", "optimal_control", RunOptimalControl, SolveCost, true},
      {"virtual_coupling", "virtual", RunVirtualCoupling, Steps, false},
  };
  static_assert(std::variant_size_v<RunKindSpec> == 3, "one RunKinds() entry per RunKindSpec alternative");
  return kinds;
}

const RunKind& KindOf(const Scenario& s) {
  XSTIFF_CHECK(s.kind.index() < RunKinds().size());
  return RunKinds()[s.kind.index()];
}

RunResult RunScenario(const Scenario& s) { return KindOf(s).run(s); }

}  // namespace xstiff
