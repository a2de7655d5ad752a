// A model used as a testbed starts clean (scenario_model.h): the three traps of issue 13 —
// the model's own damping, its actuators and its joint springs — are off unless the scenario
// keeps them, and what stays on is listed (metrics.json "model_settings").
#include <gtest/gtest.h>

#include <cmath>

#include "run/run_kinds.h"
#include "run/variant_outcome.h"
#include "scenario/scenario_model.h"
#include "stiffness/scaled_inertia_law.h"
#include "test_support.h"

namespace xstiff {
namespace {

// A two-joint arm in the UR5e's manner: the shoulder carries 200 N·m·s/rad of damping (as
// Menagerie's ur5e.xml does), frictionloss, a joint spring, and a position servo pulling to 0.
constexpr const char* kArm = R"(<mujoco>
  <option gravity="0 0 0"/>
  <worldbody>
    <body name="upper">
      <joint name="shoulder" type="hinge" axis="0 1 0" damping="200" frictionloss="1" stiffness="%S" armature="0.1"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04" mass="2"/>
      <body name="fore" pos="0.4 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" mass="1"/>
        <site name="ee" pos="0.3 0 0"/>
      </body>
    </body>
  </worldbody>
  <actuator><position name="servo" joint="%A" kp="500"/></actuator>
</mujoco>)";

Scenario ArmScenario(const std::string& name, double spring, const std::string& servo_joint) {
  std::string xml = kArm;
  xml.replace(xml.find("%S"), 2, std::to_string(spring));
  xml.replace(xml.find("%A"), 2, servo_joint);
  const auto dir = test::TempDir("model_settings_" + name);
  test::WriteText(dir / "arm.xml", xml);
  Scenario s;
  s.name = name;
  s.model = (dir / "arm.xml").string();
  s.duration = 2;
  s.timestep = 0.001;
  s.gravity = false;
  s.initial.q = {0.3, 0.2};
  s.initial.qd = {0, 0};
  s.stiffness.law = "none";
  return s;
}

double FinalQ(const RunResult& r, const std::string& joint) {
  const Eigen::VectorXd q = r.recording.Column("q:" + joint);
  return q[q.size() - 1];
}

// damping: a joint given 1 rad/s with no stiffness coasts freely by default; with the model's
// 200 N·m·s/rad it stops within a few ms (time constant ≈ I/c ≈ 0.2/200 s)
TEST(ModelSettings, ModelDampingIsOffByDefaultAndKeptWithDampingModel) {
  Scenario s = ArmScenario("damping", 0, "elbow");
  s.initial.qd = {1, 0};
  const ModelPtr clean = PrepareModel(s);
  const int shoulder = mj_name2id(clean.get(), mjOBJ_JOINT, "shoulder");
  EXPECT_EQ(clean->dof_damping[clean->jnt_dofadr[shoulder]], 0);
  EXPECT_EQ(clean->dof_frictionloss[clean->jnt_dofadr[shoulder]], 0);
  const VariantOutcome off = RunVariant(s);
  ASSERT_FALSE(off.run.diverged()) << off.run.reason;
  EXPECT_GT(std::abs(FinalQ(off.run, "shoulder") - 0.3), 0.5);  // coasted about 1 rad/s × 2 s (elbow shares it)
  for (const std::string& line : off.model_settings) EXPECT_EQ(line.find("damping"), std::string::npos) << line;

  s.damping_model = true;
  const VariantOutcome kept = RunVariant(s);
  ASSERT_FALSE(kept.run.diverged()) << kept.run.reason;
  EXPECT_LT(std::abs(FinalQ(kept.run, "shoulder") - 0.3), 0.01);
  bool listed = false;
  for (const std::string& line : kept.model_settings) listed = listed || line == "damping (model): shoulder 200 N·m·s/rad";
  EXPECT_TRUE(listed) << ::testing::PrintToString(kept.model_settings);
}

// actuators: a position servo pulling the elbow to 0 has no effect by default (the elbow stays
// at 0.2 with no stiffness and no velocity); kept, it pulls the elbow through 0 and is listed
TEST(ModelSettings, ModelActuatorsExertNoForceByDefault) {
  Scenario s = ArmScenario("actuators", 0, "elbow");
  const VariantOutcome off = RunVariant(s);
  ASSERT_FALSE(off.run.diverged()) << off.run.reason;
  EXPECT_NEAR(FinalQ(off.run, "elbow"), 0.2, 1e-12);
  EXPECT_NEAR(FinalQ(off.run, "shoulder"), 0.3, 1e-12);

  s.model_actuators = ModelActuators::kKeep;
  s.divergence.energy_growth = 0;  // the servo's work is not in E:total: the growth check would stop the run
  const VariantOutcome kept = RunVariant(s);
  ASSERT_FALSE(kept.run.diverged()) << kept.run.reason;
  // an undamped servo: the elbow swings about 0 between ±0.2, so it passes through q < 0
  EXPECT_LT(kept.run.recording.Column("q:elbow").minCoeff(), -0.1);
  bool listed = false;
  for (const std::string& line : kept.model_settings) listed = listed || line == "actuator (model, kept): servo";
  EXPECT_TRUE(listed) << ::testing::PrintToString(kept.model_settings);
}

// joint springs: the model's jnt_stiffness would pull the shoulder back towards 0; zeroed, the
// scenario's stiffness law (here none) is the only spring and the arm stays where it starts
TEST(ModelSettings, ModelJointSpringsAreZeroed) {
  Scenario s = ArmScenario("springs", 300, "elbow");
  const ModelPtr m = PrepareModel(s);
  for (int j = 0; j < m->njnt; ++j) EXPECT_EQ(m->jnt_stiffness[j], 0);
  s.damping_model = true;  // keeping damping does not bring the springs back
  const VariantOutcome o = RunVariant(s);
  ASSERT_FALSE(o.run.diverged()) << o.run.reason;
  EXPECT_NEAR(FinalQ(o.run, "shoulder"), 0.3, 1e-12);
  // armature stays (part of M(q)) and is listed
  bool armature = false;
  for (const std::string& line : o.model_settings) armature = armature || line.rfind("armature", 0) == 0;
  EXPECT_TRUE(armature) << ::testing::PrintToString(o.model_settings);
}

}  // namespace
}  // namespace xstiff
