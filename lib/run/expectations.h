// Checks a run's metrics against its scenario's expectations (min/max, inclusive).
#pragma once

#include <string>
#include <vector>

#include "metrics/run_metrics.h"
#include "scenario/scenario.h"

namespace xstiff {

struct ExpectationResult {
  Expectation expectation;
  bool has_value = false;  // false: the metric was not computed (run too short, diverged)
  double value = 0;
  bool pass = false;
  // false: the metric cannot be trusted for this run (metrics/frequency_resolution.h: the
  // recording does not resolve it); the expectation then neither passes nor is met
  bool decidable = true;
};

// `undecidable`: metrics whose values the run cannot vouch for; an expectation on one is not
// decidable and does not pass.
std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expect, const MetricValues& values,
                                                    const std::vector<std::string>& undecidable = {});

// "fit_min >= 0.999", "0.1 <= x <= 0.2"
std::string DescribeBound(const Expectation& e);

}  // namespace xstiff
