// Judges the paper's claims (report: claims:) against the variants' metrics.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "metrics/run_metrics.h"
#include "scenario/report_spec.h"

namespace xstiff {

enum class Verdict { kReproduced, kPartly, kNotReproduced, kUnknown };
const char* VerdictName(Verdict v);

struct ClaimResult {
  const Claim* claim = nullptr;
  bool holds = false;
  bool known = false;             // every metric it needs was computed
  bool holds_somewhere = false;   // a sweep: it holds at some grid points (claim_points.h)
  std::vector<std::string> evidence;  // one line per check, with the numbers
};

using MetricsByVariant = std::map<std::string, MetricValues>;

ClaimResult EvaluateClaim(const Claim& claim, const MetricsByVariant& metrics);

// reproduced: every claim holds; not reproduced: none does, nor at any grid point of a sweep;
// partly: some (or some only at some grid points); unknown: no claims or a metric is missing.
Verdict OverallVerdict(const std::vector<ClaimResult>& results);

}  // namespace xstiff
