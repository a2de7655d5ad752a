// The metrics of one run, computed from its recording (definitions in docs/metrics.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "record/recording.h"

namespace xstiff {

struct MetricInputs {
  std::vector<std::string> joints;  // joint names, as in the recording's q:/qd: columns
  double omega_nominal = 0;         // rad/s for orbit closure; 0 leaves it out
  double skip = 0;                  // s left out at the start
};

using MetricValues = std::map<std::string, double>;

MetricValues ComputeMetrics(const Recording& rec, const MetricInputs& in);

}  // namespace xstiff
