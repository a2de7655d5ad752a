// `joints:` (issue 13) chooses the joints that take part in any run kind: the stiffness law acts
// on them (except a throw's, which acts on every joint, Eq. 12) and the metrics cover only them
// (scenario text loaded in memory; through a file: tests/e2e/joint_selection_test.cc).
#include <gtest/gtest.h>

#include "run/variant_outcome.h"
#include "scenario_runs.h"
#include "test_support.h"

namespace xstiff {
namespace {

using test::Load;

TEST(JointSelection, WithoutTheKeyTheLawsJointsTakePartElseEveryJoint) {
  const Scenario law = Load("model: ../models/double_pendulum.xml\nstiffness: {law: diagonal, k: 50, joints: [joint1]}\n");
  EXPECT_EQ(law.joints, (std::vector<std::string>{"joint1"}));
  const Scenario all = Load("model: ../models/double_pendulum.xml\nstiffness: {law: diagonal, k: 50}\n");
  EXPECT_TRUE(all.joints.empty());
  EXPECT_EQ(ResolvedScenarioYaml(all).find("\njoints:"), std::string::npos);  // as before the key existed
}

TEST(JointSelection, AThrowMeasuresTheChosenJointsButItsLawActsOnEveryJoint) {
  const Scenario s = Load("model: ../models/double_pendulum.xml\njoints: [joint2]\ninitial: {q: [0, 0]}\n"
                          "stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\n"
                          "optimal_control: {T: 0.2, N: 10, theta_dot_max: 2}\n");
  EXPECT_EQ(s.joints, (std::vector<std::string>{"joint2"}));
  EXPECT_TRUE(s.stiffness.joints.empty());
}

}  // namespace
}  // namespace xstiff
