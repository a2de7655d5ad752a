#include "report/claim_points.h"

#include <algorithm>

#include "common/join.h"

namespace xstiff {

std::vector<ClaimAtPoint> ClaimByPoint(const Claim& claim, const ScenarioFile& file, const MetricsByVariant& metrics) {
  std::vector<ClaimAtPoint> out;
  if (file.sweep.empty()) return out;
  std::vector<std::string> points;
  for (const Scenario& s : file.variants) {
    const std::string label = SweepPointLabel(s.sweep);
    if (std::find(points.begin(), points.end(), label) == points.end()) points.push_back(label);
  }
  for (const std::string& point : points) {
    std::vector<std::string> runs;
    for (const Scenario& s : file.variants) {
      if (SweepPointLabel(s.sweep) == point) runs.push_back(s.variant);
    }
    Claim at{claim.text, {}};
    for (const ClaimCheck& c : claim.checks) {
      if (std::find(runs.begin(), runs.end(), c.variant) != runs.end()) at.checks.push_back(c);
    }
    if (at.checks.empty()) continue;
    const ClaimResult r = EvaluateClaim(at, metrics);
    out.push_back({point, r.holds, r.known});
  }
  return out;
}

std::string ClaimByPointLine(const std::vector<ClaimAtPoint>& points) {
  std::vector<std::string> holds, fails, unknown;
  for (const ClaimAtPoint& p : points) (p.holds ? holds : p.known ? fails : unknown).push_back(p.point);
  std::string line;
  auto add = [&](const char* what, const std::vector<std::string>& labels) {
    if (labels.empty()) return;
    line += (line.empty() ? "" : "; ") + std::string(what) + " " + Join(labels, ", ");
  };
  add("holds at", holds);
  add("fails at", fails);
  add("not judged at", unknown);
  return line;
}

}  // namespace xstiff
