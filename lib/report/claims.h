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
  bool applicable = true;         // no check reads a metric fixed by the model's structure
  bool holds_somewhere = false;   // a sweep: it holds at some grid points (claim_points.h)
  std::vector<std::string> evidence;  // one line per check, with the numbers
};

using MetricsByVariant = std::map<std::string, MetricValues>;
// per variant, the metrics that are zero by the model's structure (metrics.json
// "not_applicable_metrics"): metric → why
using NotApplicableByVariant = std::map<std::string, std::map<std::string, std::string>>;

// A check on a not-applicable metric makes the claim not applicable: a value fixed by the
// model's structure cannot confirm (or refute) what the paper says about the motion.
ClaimResult EvaluateClaim(const Claim& claim, const MetricsByVariant& metrics,
                          const NotApplicableByVariant& not_applicable = {});

// reproduced: every applicable claim holds; not reproduced: none does, nor at any grid point of
// a sweep; partly: some (or some only at some grid points); unknown: no applicable claims or a
// metric is missing.
Verdict OverallVerdict(const std::vector<ClaimResult>& results);

}  // namespace xstiff
