// `joints:` (issue 13) chooses the joints that take part in any run kind: the stiffness law acts
// on them (except a throw's, which acts on every joint, Eq. 12) and the metrics cover only them;
// here the resolved scenario is written and loaded again (the rest: tests/unit/scenario/).
#include <gtest/gtest.h>

#include "run/variant_outcome.h"
#include "scenario_runs.h"
#include "test_support.h"

namespace xstiff {
namespace {

using test::Load;

TEST(JointSelection, TheLawActsOnTheChosenJointsAndOnlyTheyAreMeasured) {
  const Scenario s = Load("model: ../models/double_pendulum.xml\nduration: 2\ngravity: false\n"
                          "joints: [joint2]\ninitial: {qd: [0.5, 0.5]}\nstiffness: {law: diagonal, k: 50}\n");
  EXPECT_EQ(s.joints, (std::vector<std::string>{"joint2"}));
  EXPECT_EQ(s.stiffness.joints, (std::vector<std::string>{"joint2"}));
  const VariantOutcome o = RunVariant(s);
  ASSERT_FALSE(o.run.diverged()) << o.run.reason;
  EXPECT_TRUE(o.metrics.count("fit:joint2"));
  EXPECT_FALSE(o.metrics.count("fit:joint1"));
  EXPECT_FALSE(o.metrics.count("omega:joint1"));
  // joint1 is free (no spring), joint2 springs back: both move, the recording keeps both
  EXPECT_TRUE(o.run.recording.Find("q:joint1") >= 0);

  // the resolved scenario names the joints and loads back to the same text
  const std::string resolved = ResolvedScenarioYaml(s);
  EXPECT_NE(resolved.find("\njoints: [joint2]\n"), std::string::npos) << resolved;
  const std::filesystem::path dir = test::TempDir("joint_selection");
  test::WriteText(dir / "scenario.yaml", resolved);
  EXPECT_EQ(ResolvedScenarioYaml(LoadScenarioFile((dir / "scenario.yaml").string()).variants.front()), resolved);
}

}  // namespace
}  // namespace xstiff
