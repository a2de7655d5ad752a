#include "run/expectations.h"

#include <algorithm>

#include "record/csv_writer.h"

namespace xstiff {

std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expect, const MetricValues& values,
                                                    const std::vector<std::string>& undecidable) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : expect) {
    ExpectationResult r{e};
    auto it = values.find(e.metric);
    if (it != values.end()) {
      r.has_value = true;
      r.value = it->second;
      r.pass = (!e.min || r.value >= *e.min) && (!e.max || r.value <= *e.max);  // NaN fails both
    }
    if (std::find(undecidable.begin(), undecidable.end(), e.metric) != undecidable.end()) {
      r.decidable = false;
      r.pass = false;
    }
    results.push_back(r);
  }
  return results;
}

std::string DescribeBound(const Expectation& e) {
  if (e.min && e.max) return FormatDouble(*e.min) + " <= " + e.metric + " <= " + FormatDouble(*e.max);
  if (e.min) return e.metric + " >= " + FormatDouble(*e.min);
  return e.metric + " <= " + FormatDouble(*e.max);
}

}  // namespace xstiff
