// `virtual:`: the coupled robot of Eq. (6)-(7) with the virtual human (virtual/).
#include "run/run_kinds.h"
#include "virtual/virtual_coupling_run.h"

namespace xstiff {
namespace {

RunResult Run(const Scenario& s, const PartStore&) { return RunVirtualCoupling(s); }
double Steps(const Scenario& s) { return s.duration / s.timestep; }  // simulations by steps

}  // namespace

RunKind VirtualCouplingKind() { return {"virtual_coupling", "virtual", Run, Steps, false, {}}; }

}  // namespace xstiff
