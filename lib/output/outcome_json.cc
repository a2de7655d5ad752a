#include "output/outcome_json.h"

namespace xstiff {

Json MetricsJson(const MetricValues& values) {
  Json j = Json::object();
  for (const auto& [name, value] : values) j[name] = value;  // NaN/Inf become null
  return j;
}

Json ChecksJson(const std::vector<ExpectationResult>& checks) {
  Json list = Json::array();
  for (const ExpectationResult& c : checks) {
    Json e;
    e["metric"] = c.expectation.metric;
    if (c.expectation.min) e["min"] = *c.expectation.min;
    if (c.expectation.max) e["max"] = *c.expectation.max;
    e["value"] = c.has_value ? Json(c.value) : Json(nullptr);
    e["pass"] = c.pass;
    if (!c.decidable) e["decidable"] = false;  // only when not: metrics.json of a resolved run is unchanged
    e["defined_at"] = c.expectation.location;
    list.push_back(e);
  }
  return list;
}

Json ConstraintsJson(const std::vector<ConstraintActivity>& activity) {
  Json list = Json::array();
  for (const ConstraintActivity& a : activity) {
    Json e;
    e["kind"] = a.kind;
    e["name"] = a.name;
    e["steps"] = a.steps;
    e["first_time"] = a.first_time;
    e["last_time"] = a.last_time;
    e["peak_force"] = a.peak_force;
    list.push_back(e);
  }
  return list;
}

}  // namespace xstiff
