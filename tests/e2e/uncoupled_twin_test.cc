// Law uncoupled_twin's scenario keys: parsed from a file and written back, bad ones named (the
// law against closed forms: tests/unit/stiffness/uncoupled_twin_test.cc).
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "model/model.h"
#include "scenario/scenario.h"
#include "scenario_fixture.h"
#include "stiffness/law_registry.h"
#include "stiffness/stiffness_builder.h"
#include "stiffness/uncoupled_twin_law.h"
#include "test_support.h"

namespace xstiff {
namespace {

// The loader reads every key, and the resolved scenario writes them back to the same text.
class TwinScenario : public test::DoublePendulumScenario {
 protected:
  TwinScenario() : DoublePendulumScenario("twin_scenario") {}
};

TEST_F(TwinScenario, ParametersAreParsedAndWrittenBack) {
  const ScenarioFile file = Load(
      "duration: 0.1\ninitial: {qd: [3, -2]}\n"
      "variants:\n"
      "  diag: {stiffness: {law: uncoupled_twin, lambda: 50, match: diagonal}}\n"
      "  energy: {stiffness: {law: uncoupled_twin, lambda: 40, match: energy}}\n"
      "  energy_dir: {stiffness: {law: uncoupled_twin, lambda: 40, match: energy, direction: [1, 0.5]}}\n"
      "  frob: {stiffness: {law: uncoupled_twin, lambda: 30, match: frobenius}}\n"
      "  low: {stiffness: {law: uncoupled_twin, lambda: 20, match: lowest_frequency}}\n");
  ASSERT_EQ(file.variants.size(), 5u);
  const std::vector<std::pair<double, TwinMatch>> expected = {{50, TwinMatch::kDiagonal},
                                                              {40, TwinMatch::kEnergy},
                                                              {40, TwinMatch::kEnergy},
                                                              {30, TwinMatch::kFrobenius},
                                                              {20, TwinMatch::kLowestFrequency}};
  for (size_t i = 0; i < expected.size(); ++i) {
    const Scenario& s = file.variants[i];
    SCOPED_TRACE(s.variant);
    const auto& p = ParamsOf<UncoupledTwinParams>(s.stiffness);
    EXPECT_EQ(p.lambda, expected[i].first);
    EXPECT_EQ(p.match, expected[i].second);
    EXPECT_EQ(s.metrics.omega_nominal, std::sqrt(expected[i].first));  // closure over the coupled period
    const std::string text = ResolvedScenarioYaml(s);
    EXPECT_NE(text.find(std::string("match: ") + NameOf(kTwinMatchNames, p.match)), std::string::npos) << text;
    const ScenarioFile again = LoadScenarioText(text, (dir / "again.yaml").string());
    ASSERT_EQ(again.variants.size(), 1u);
    EXPECT_EQ(ResolvedScenarioYaml(again.variants[0]), text);
  }
  EXPECT_EQ(ParamsOf<UncoupledTwinParams>(file.variants[2].stiffness).direction, (std::vector<double>{1, 0.5}));
}

TEST_F(TwinScenario, BadParametersNameTheKey) {
  EXPECT_NE(Error("stiffness: {law: uncoupled_twin, lambda: 50}\n").find("stiffness.match"), std::string::npos);
  EXPECT_NE(Error("stiffness: {law: uncoupled_twin, lambda: 50, match: trace}\n").find("lowest_frequency"),
            std::string::npos);
  // Starts at rest at q_ref: the energy twin has no deflection to match
  EXPECT_NE(Error("stiffness: {law: uncoupled_twin, lambda: 50, match: energy}\n").find("give direction"),
            std::string::npos);
}

}  // namespace
}  // namespace xstiff
