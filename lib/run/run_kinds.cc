#include "run/run_kinds.h"

#include "common/errors.h"

namespace xstiff {

const std::vector<RunKind>& RunKinds() {
  // one line per kind, in RunKindSpec's order
  static const std::vector<RunKind> kinds = {
      FreeSimulationKind(),
      OptimalControlKind(),
      VirtualCouplingKind(),
  };
  static_assert(std::variant_size_v<RunKindSpec> == 3, "one RunKinds() entry per RunKindSpec alternative");
  return kinds;
}

const RunKind& KindOf(const Scenario& s) {
  XSTIFF_CHECK(s.kind.index() < RunKinds().size());
  return RunKinds()[s.kind.index()];
}

RunResult RunScenario(const Scenario& s, const PartStore& parts) { return KindOf(s).run(s, parts); }

}  // namespace xstiff
