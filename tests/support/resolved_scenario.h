// The resolved-scenario fixed point (load → ResolvedScenarioYaml → load): shared by
// tests/unit/scenario/scenario_roundtrip_test.cc and tests/e2e/scenario_roundtrip_test.cc.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "output/provenance.h"
#include "scenario/scenario.h"

namespace xstiff::test {

// Where a batch saves the run's resolved scenario; the text is loaded as if it were that file,
// which is never read (so the model path must not resolve from its folder).
inline std::string SavedPath(const Scenario& s) { return "out/" + s.name + "/" + s.variant + "/scenario.yaml"; }

// The one run the resolved text of s loads back to.
inline Scenario LoadResolved(const Scenario& s) {
  const ScenarioFile again = LoadScenarioText(ResolvedScenarioYaml(s), SavedPath(s));
  EXPECT_EQ(again.variants.size(), 1u);
  return again.variants.at(0);
}

inline void ExpectFixedPoint(const Scenario& s) {
  SCOPED_TRACE(s.name + "/" + s.variant);
  const Scenario again = LoadResolved(s);
  EXPECT_EQ(again.name, s.name);
  EXPECT_EQ(again.variant, s.variant);
  EXPECT_EQ(again.source_file, s.source_file);
  EXPECT_EQ(again.source_hash, s.source_hash);
  EXPECT_EQ(again.model, s.model);
  EXPECT_EQ(ResolvedScenarioYaml(again), ResolvedScenarioYaml(s));
  EXPECT_EQ(ResolvedHash(again), ResolvedHash(s));
}

}  // namespace xstiff::test
