// One run of a scenario, loaded or run in the test process, and its metrics: helpers shared by
// the unit and e2e halves of a concern (tests/unit/..., tests/e2e/...).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run/variant_outcome.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff::test {

// The one run of scenario text `yaml`, loaded as if it were the file SourcePath(scenarios/
// joint_selection_test.yaml), which is never read (relative paths resolve from scenarios/).
inline Scenario Load(const std::string& yaml) {
  const std::string path = SourcePath("scenarios/joint_selection_test.yaml");  // never read
  const ScenarioFile file = LoadScenarioText(yaml, path);
  EXPECT_EQ(file.variants.size(), 1u);
  return file.variants.front();
}

// The run of `variant` in the scenario file at `path`, run in this process.
inline VariantOutcome RunOnly(const std::string& path, const std::string& variant) {
  for (const Scenario& s : LoadScenarioFile(path).variants) {
    if (s.variant == variant) return RunVariant(s);
  }
  ADD_FAILURE() << "no variant " << variant;
  return VariantOutcome();
}

inline double Metric(const VariantOutcome& o, const std::string& name) {
  auto it = o.metrics.find(name);
  EXPECT_NE(it, o.metrics.end()) << "metric " << name << " missing";
  return it == o.metrics.end() ? NAN : it->second;
}

// the coupled variant of Figs. 3-4, cut to `duration` s
inline Scenario PushScenario(double duration) {
  for (Scenario s : LoadScenarioFile(SourcePath("scenarios/fig03_04_push.yaml")).variants) {
    if (s.variant != "coupled") continue;
    s.duration = duration;
    return s;
  }
  ADD_FAILURE() << "no coupled variant";
  return Scenario();
}

}  // namespace xstiff::test
