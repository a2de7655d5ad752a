// The installed stiffness plugin (<xstiff/stiffness.h>, <xstiff/stiffness_c.h>, issue 17): a
// host program that steps MuJoCo itself gets the same force as xstiff's own runs, keeps its own
// mjcb_passive, and is refused under another MuJoCo.
#include <gtest/gtest.h>
#include <xstiff/stiffness.h>
#include <xstiff/stiffness_c.h>

#include <thread>

#include "model/model.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "stiffness/model_custom_stiffness.h"
#include "stiffness/plugin_version.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_spec.h"
#include "test_support.h"

namespace xstiff {
namespace {

const char kModel[] = "examples/consumer/double_pendulum_stiff.xml";  // K = 50·M(0) in <custom>
const std::vector<double> kQ = {0.1, -0.2};                          // rad, off q_ref = 0

// the double pendulum with these <custom> fields
ModelPtr PendulumWith(const std::string& custom) {
  std::string xml = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
  xml.insert(xml.rfind("</mujoco>"), "<custom>" + custom + "</custom>\n");
  return LoadModelFromString(xml);
}

std::vector<double> PassiveAt(const mjModel* m, mjData* d, const std::vector<double>& q) {
  mju_copy(d->qpos, q.data(), m->nq);
  mj_forward(m, d);
  return std::vector<double>(d->qfrc_passive, d->qfrc_passive + m->nv);
}

void ExpectNear(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << "dof " << i;
}

// a host program's own passive forces: one installed before attaching (+1.5 N·m on dof 0),
// one after, which calls the callback it found as MuJoCo hosts do (+2.5 N·m on dof 1)
bool g_before_active = false, g_after_active = false;
mjfGeneric g_after_found = nullptr;
void HostBefore(const mjModel*, mjData* d) {
  if (g_before_active) d->qfrc_passive[0] += 1.5;
}
void HostAfter(const mjModel* m, mjData* d) {
  if (g_after_found) g_after_found(m, d);
  if (g_after_active) d->qfrc_passive[1] += 2.5;
}

// puts mjcb_passive back as it was for the tests that follow in this process
struct RestorePassiveCallback {
  mjfGeneric saved = mjcb_passive;
  ~RestorePassiveCallback() {
    mjcb_passive = saved;
    g_before_active = g_after_active = false;
    g_after_found = nullptr;
  }
};

TEST(Plugin, CApiGivesTheForceOfTheCliPath) {
  // the CLI's path: a scenario without a stiffness section takes the model's <custom> fields
  const ScenarioFile file =
      LoadScenarioText(std::string("model: ../") + kModel + "\ngravity: false\ninitial: {q: [0.1, -0.2]}\n",
                       test::SourcePath("scenarios/plugin_test.yaml"));
  Simulation sim(file.variants.at(0));
  const std::vector<double> cli(sim.data()->qfrc_passive, sim.data()->qfrc_passive + sim.model()->nv);
  ASSERT_NE(cli[0], 0.0);

  ModelPtr m = LoadModel(test::SourcePath(kModel));
  DataPtr d = MakeData(m.get());
  ASSERT_EQ(xstiff_attach(m.get(), d.get()), XSTIFF_OK) << xstiff_last_error();
  ExpectNear(PassiveAt(m.get(), d.get(), kQ), cli);
  xstiff_detach(m.get(), d.get());
  ExpectNear(PassiveAt(m.get(), d.get(), kQ), {0, 0});
}

TEST(Plugin, CppSpecGivesTheForceOfTheCustomFields) {
  ModelPtr m = LoadModel(test::SourcePath(kModel));
  DataPtr from_custom = MakeData(m.get()), from_spec = MakeData(m.get());
  EXPECT_TRUE(AttachStiffness(m.get(), from_custom.get()).empty());
  StiffnessSpec spec;
  spec.law = "scaled_inertia";
  spec.params = ScaledInertiaParams{50, StiffnessMode::kFixed};
  AttachStiffness(m.get(), from_spec.get(), spec);  // q_ref = qpos now, 0
  ExpectNear(PassiveAt(m.get(), from_spec.get(), kQ), PassiveAt(m.get(), from_custom.get(), kQ));
  DetachStiffness(m.get(), from_custom.get());
  DetachStiffness(m.get(), from_spec.get());
}

TEST(Plugin, KeepsTheHostsPassiveCallback) {
  RestorePassiveCallback restore;
  ModelPtr m = LoadModel(test::SourcePath(kModel));
  DataPtr bare = MakeData(m.get()), d = MakeData(m.get());
  ASSERT_EQ(xstiff_attach(m.get(), bare.get()), XSTIFF_OK);
  const std::vector<double> spring = PassiveAt(m.get(), bare.get(), kQ);
  xstiff_detach(m.get(), bare.get());

  // installed before attaching: it keeps running, and the spring adds to it
  mjcb_passive = HostBefore;
  g_before_active = true;
  ASSERT_EQ(xstiff_attach(m.get(), d.get()), XSTIFF_OK) << xstiff_last_error();
  EXPECT_TRUE(mjcb_passive != HostBefore);
  ExpectNear(PassiveAt(m.get(), d.get(), kQ), {spring[0] + 1.5, spring[1]});
  xstiff_detach(m.get(), d.get());
  ExpectNear(PassiveAt(m.get(), d.get(), kQ), {1.5, 0});
  g_before_active = false;

  // installed after attaching, chaining to xstiff's: each force once
  ASSERT_EQ(xstiff_attach(m.get(), d.get()), XSTIFF_OK);
  g_after_found = mjcb_passive;
  g_after_active = true;
  mjcb_passive = HostAfter;
  ExpectNear(PassiveAt(m.get(), d.get(), kQ), {spring[0], spring[1] + 2.5});
  // attaching again puts xstiff's callback back in front and chains to the host's, which
  // chains back: the re-entry is ignored, still each force once
  ASSERT_EQ(xstiff_attach(m.get(), d.get()), XSTIFF_OK);
  EXPECT_TRUE(mjcb_passive != HostAfter);
  ExpectNear(PassiveAt(m.get(), d.get(), kQ), {spring[0], spring[1] + 2.5});
  xstiff_detach(m.get(), d.get());
}

// qpos after 2000 steps from qd = (v, −v), with the stiffness attached or not
std::vector<double> StepAttached(const mjModel* m, double v, bool attach = true) {
  DataPtr d = MakeData(m);
  if (attach) {
    EXPECT_EQ(xstiff_attach(m, d.get()), XSTIFF_OK);
  }
  d->qvel[0] = v, d->qvel[1] = -v;
  for (int i = 0; i < 2000; ++i) mj_step(m, d.get());
  xstiff_detach(m, d.get());
  return std::vector<double>(d->qpos, d->qpos + m->nq);
}

TEST(Plugin, AttachedDataStepInTheirOwnThreadsAsAlone) {
  ModelPtr m = LoadModel(test::SourcePath(kModel));
  const std::vector<double> alone_a = StepAttached(m.get(), 0.5), alone_b = StepAttached(m.get(), -1.0);
  ASSERT_NE(alone_a, StepAttached(m.get(), 0.5, /*attach=*/false));  // the spring acts
  std::vector<double> a, b;
  std::thread ta([&] { a = StepAttached(m.get(), 0.5); }), tb([&] { b = StepAttached(m.get(), -1.0); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, alone_a);  // bit for bit
  EXPECT_EQ(b, alone_b);
}

TEST(Plugin, RefusesAnotherMujocoVersion) {
  ModelPtr m = LoadModel(test::SourcePath(kModel));
  DataPtr d = MakeData(m.get());
  const int other = mjVERSION_HEADER + 1;
  EXPECT_EQ(AttachFromModelC(m.get(), d.get(), other), XSTIFF_ERROR_MUJOCO_VERSION);
  const std::string message = xstiff_last_error();
  EXPECT_NE(message.find("built against MuJoCo 2.2.2 (mjVERSION_HEADER 222)"), std::string::npos) << message;
  EXPECT_NE(message.find("runs MuJoCo 2.2.3 (mj_version() 223)"), std::string::npos) << message;
  ExpectNear(PassiveAt(m.get(), d.get(), kQ), {0, 0});  // nothing attached
  EXPECT_THROW(CheckMujocoVersion(other), MujocoVersionError);
  EXPECT_NO_THROW(CheckMujocoVersion(mj_version()));
  EXPECT_EQ(xstiff_mujoco_version(), mjVERSION_HEADER);
  EXPECT_STREQ(xstiff_version(), XSTIFF_VERSION);
}

TEST(Plugin, CApiNamesWhatIsMissing) {
  ModelPtr none = PendulumWith("<numeric name=\"xstiff_lambda\" data=\"50\"/>");
  DataPtr d = MakeData(none.get());
  EXPECT_EQ(xstiff_attach(none.get(), d.get()), XSTIFF_ERROR_NO_STIFFNESS);
  EXPECT_NE(std::string(xstiff_last_error()).find("xstiff_law"), std::string::npos);

  ModelPtr no_lambda = PendulumWith("<text name=\"xstiff_law\" data=\"scaled_inertia\"/>");
  DataPtr d2 = MakeData(no_lambda.get());
  EXPECT_EQ(xstiff_attach(no_lambda.get(), d2.get()), XSTIFF_ERROR_INPUT);
  EXPECT_NE(std::string(xstiff_last_error()).find("xstiff_lambda: missing"), std::string::npos) << xstiff_last_error();

  ModelPtr bad_joint = PendulumWith("<text name=\"xstiff_law\" data=\"diagonal\"/><numeric name=\"xstiff_k\" "
                                    "data=\"50\"/><text name=\"xstiff_joints\" data=\"joint3\"/>");
  DataPtr d3 = MakeData(bad_joint.get());
  EXPECT_EQ(xstiff_attach(bad_joint.get(), d3.get()), XSTIFF_ERROR_INPUT);
  EXPECT_NE(std::string(xstiff_last_error()).find("joint3"), std::string::npos) << xstiff_last_error();
  EXPECT_EQ(xstiff_attach(nullptr, d3.get()), XSTIFF_ERROR_INTERNAL);
}

TEST(Plugin, CustomFieldsCarryJointsAndReference) {
  ModelPtr m = PendulumWith("<text name=\"xstiff_law\" data=\"diagonal\"/><numeric name=\"xstiff_k\" data=\"50\"/>"
                            "<text name=\"xstiff_joints\" data=\" joint2 \"/><numeric name=\"xstiff_q_ref\" "
                            "data=\"0.3\"/><numeric name=\"xstiff_allow_indefinite\" data=\"1\"/>");
  const std::optional<StiffnessSpec> spec = StiffnessFromModel(m.get());
  ASSERT_TRUE(spec);
  EXPECT_EQ(spec->joints, (std::vector<std::string>{"joint2"}));
  EXPECT_EQ(spec->q_ref, (std::vector<double>{0.3}));
  EXPECT_TRUE(spec->allow_indefinite);
  DataPtr d = MakeData(m.get());
  ASSERT_EQ(xstiff_attach(m.get(), d.get()), XSTIFF_OK) << xstiff_last_error();
  ExpectNear(PassiveAt(m.get(), d.get(), {0.1, 0.1}), {0, -50 * (0.1 - 0.3)});  // joint2 only
  xstiff_detach(m.get(), d.get());
}

}  // namespace
}  // namespace xstiff
