// The plugin's <custom> fields read strictly (issue 26, class 6), the same through the CLI's
// loader and the C API: a flag is 0 or 1, xstiff_joints names at least one joint and none twice.
// Each refusal names the field.
#include <gtest/gtest.h>
#include <xstiff/stiffness_c.h>

#include "common/errors.h"
#include "model/model.h"
#include "stiffness/model_custom_stiffness.h"
#include "test_support.h"

namespace xstiff {
namespace {

ModelPtr PendulumWith(const std::string& custom) {
  std::string xml = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
  xml.insert(xml.rfind("</mujoco>"), "<custom>" + custom + "</custom>\n");
  return LoadModelFromString(xml);
}

// the C API's error for the model, or "" if it attached
std::string CApiError(const mjModel* m) {
  DataPtr d = MakeData(m);
  const int code = xstiff_attach(m, d.get());
  if (code == XSTIFF_OK) {
    xstiff_detach(m, d.get());
    return "";
  }
  EXPECT_EQ(code, XSTIFF_ERROR_INPUT);
  return xstiff_last_error();
}

std::string LoaderError(const mjModel* m) {
  try {
    StiffnessFromModel(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kDiagonal = "<text name=\"xstiff_law\" data=\"diagonal\"/><numeric name=\"xstiff_k\" data=\"50\"/>";
const std::string kScaled = "<text name=\"xstiff_law\" data=\"scaled_inertia\"/><numeric name=\"xstiff_lambda\" data=\"50\"/>";

TEST(CustomFieldsStrict, AJointNamedTwiceIsRefusedByBothPaths) {
  const ModelPtr m = PendulumWith(kDiagonal + "<text name=\"xstiff_joints\" data=\"joint1 joint1\"/>");
  for (const std::string& error : {LoaderError(m.get()), CApiError(m.get())}) {
    EXPECT_NE(error.find("xstiff_joints"), std::string::npos) << error;
    EXPECT_NE(error.find("'joint1' is named twice"), std::string::npos) << error;
  }
}

TEST(CustomFieldsStrict, BlankJointsAreRefusedNotReadAsEveryJoint) {
  const ModelPtr m = PendulumWith(kDiagonal + "<text name=\"xstiff_joints\" data=\"   \"/>");
  for (const std::string& error : {LoaderError(m.get()), CApiError(m.get())}) {
    EXPECT_NE(error.find("xstiff_joints: no joint named"), std::string::npos) << error;
  }
}

TEST(CustomFieldsStrict, AFlagIsZeroOrOne) {
  for (const char* bad : {"0.5", "2", "-1", "1 1"}) {
    const ModelPtr m = PendulumWith(kScaled + "<numeric name=\"xstiff_gravity_aware\" size=\"" +
                                    std::to_string(std::string(bad).find(' ') == std::string::npos ? 1 : 2) +
                                    "\" data=\"" + bad + "\"/>");
    for (const std::string& error : {LoaderError(m.get()), CApiError(m.get())}) {
      EXPECT_NE(error.find("xstiff_gravity_aware: expected a flag, 0 or 1"), std::string::npos) << bad << ": " << error;
    }
  }
  const ModelPtr indefinite = PendulumWith(kDiagonal + "<numeric name=\"xstiff_allow_indefinite\" data=\"0.5\"/>");
  EXPECT_NE(LoaderError(indefinite.get()).find("xstiff_allow_indefinite: expected a flag"), std::string::npos);
  // 0 and 1 as before
  for (const char* good : {"0", "1"}) {
    const ModelPtr m = PendulumWith(kScaled + "<numeric name=\"xstiff_gravity_aware\" data=\"" + good + "\"/>");
    EXPECT_EQ(LoaderError(m.get()), "") << good;
  }
}

TEST(CustomFieldsStrict, DistinctJointsStillLoad) {
  const ModelPtr m = PendulumWith(kDiagonal + "<text name=\"xstiff_joints\" data=\" joint2  joint1 \"/>");
  const std::optional<StiffnessSpec> spec = StiffnessFromModel(m.get());
  ASSERT_TRUE(spec);
  EXPECT_EQ(spec->joints, (std::vector<std::string>{"joint2", "joint1"}));
  EXPECT_EQ(CApiError(m.get()), "");
}

}  // namespace
}  // namespace xstiff
