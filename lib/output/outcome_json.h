// The JSON of a run's metrics and expectation checks, shared by metrics.json and
// comparison.json (NaN and Inf become null).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "metrics/run_metrics.h"
#include "record/constraint_activity.h"
#include "run/expectations.h"

namespace xstiff {

using Json = nlohmann::ordered_json;

Json MetricsJson(const MetricValues& values);
Json ChecksJson(const std::vector<ExpectationResult>& checks);
// metrics.json "constraints": one object per source that acted (record/constraint_activity.h)
Json ConstraintsJson(const std::vector<ConstraintActivity>& activity);

}  // namespace xstiff
