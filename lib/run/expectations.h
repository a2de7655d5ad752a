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
};

std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expect, const MetricValues& values);

// "fit_min >= 0.999", "0.1 <= x <= 0.2"
std::string DescribeBound(const Expectation& e);

}  // namespace xstiff
