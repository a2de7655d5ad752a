// For a file with a sweep: at which grid points each claim holds (issue 18: "the noise level at
// which the claim stops holding"). A claim's checks at a point are those on the runs at that
// point; a claim with no check at a point is not judged there.
#pragma once

#include <string>
#include <vector>

#include "report/claims.h"
#include "scenario/scenario.h"

namespace xstiff {

struct ClaimAtPoint {
  std::string point;  // the grid point's label, "noise=0.1"
  bool holds = false;
  bool known = false;
};

// In grid order (the file's variants' order); empty without a sweep.
std::vector<ClaimAtPoint> ClaimByPoint(const Claim& claim, const ScenarioFile& file, const MetricsByVariant& metrics);

// "holds at noise=0, noise=0.1; fails at noise=0.5" ("" without a sweep).
std::string ClaimByPointLine(const std::vector<ClaimAtPoint>& points);

}  // namespace xstiff
