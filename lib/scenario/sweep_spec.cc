#include "scenario/sweep_spec.h"

namespace xstiff {

std::string SweepPointLabel(const std::vector<SweepCoordinate>& point) {
  std::string out;
  for (const SweepCoordinate& c : point) out += (out.empty() ? "" : "_") + c.axis + "=" + c.label;
  return out;
}

std::string SweepRunName(const std::string& base, const std::string& point_label) {
  return base == "default" ? point_label : base + "_" + point_label;
}

}  // namespace xstiff
