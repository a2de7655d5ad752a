// The stiffness laws read from files: each law's keys in the order the resolved scenario writes
// them, and the model's <custom> fields (tests/unit/stiffness/stiffness_test.cc: the laws and
// the mjcb_passive plugin in memory).
#include <gtest/gtest.h>

#include <map>

#include "common/errors.h"
#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "stiffness/bias_cancellation.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/law_registry.h"
#include "stiffness/matrix_law.h"
#include "stiffness/model_custom_stiffness.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_builder.h"
#include "stiffness/stiffness_check.h"
#include "stiffness/uncoupled_twin_law.h"
#include "pendulum_stiffness.h"
#include "test_support.h"

namespace xstiff {
namespace {

using test::Spec;

// The parameter list of each law is the order the resolved scenario writes its keys in.
TEST(LawParams, EachLawListsItsKeysOnceInTheOrderTheyAreWritten) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"none", {}}, {"diagonal", {"k"}}, {"scaled_inertia", {"lambda", "mode", "gravity_aware"}}, {"matrix", {"K"}},
      {"uncoupled_twin", {"lambda", "match", "direction"}}};
  ASSERT_EQ(StiffnessLaws().size(), expected.size());
  for (const LawEntry& entry : StiffnessLaws()) EXPECT_EQ(entry.keys(), expected.at(entry.name)) << entry.name;
  // a copy of the parameters is a copy, not a second handle
  StiffnessSpec a = Spec("scaled_inertia");
  StiffnessSpec b = a;
  b.params.As<ScaledInertiaParams>()->lambda = 7;
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(a).lambda, 50);
  EXPECT_EQ(a.params.As<DiagonalParams>(), nullptr);
}

// The model's <custom> fields: xstiff_law, then xstiff_<key> for each parameter of that law.
class ModelCustomStiffness : public ::testing::Test {
 protected:
  // The double pendulum with these <custom> entries.
  ModelPtr Model(const std::string& custom) {
    std::string xml = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
    xml.replace(xml.find("<worldbody>"), std::string("<worldbody>").size(), "<custom>" + custom + "</custom><worldbody>");
    const auto path = test::TempDir("custom_stiffness") / "custom.xml";
    test::WriteText(path, xml);
    return LoadModel(path.string());
  }
  std::string Error(const std::string& custom) {
    try {
      StiffnessFromModel(Model(custom).get());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ModelCustomStiffness, EveryParameterIsReadFromItsXstiffField) {
  EXPECT_FALSE(StiffnessFromModel(Model("<numeric name=\"xstiff_k\" data=\"1\"/>").get()));
  const auto diagonal = StiffnessFromModel(Model(R"(<text name="xstiff_law" data="diagonal"/>
      <numeric name="xstiff_k" data="30 40"/><numeric name="xstiff_lambda" data="9"/>)").get());
  ASSERT_TRUE(diagonal);
  EXPECT_EQ(ParamsOf<DiagonalParams>(*diagonal).k, (std::vector<double>{30, 40}));  // another law's field ignored
  const auto matrix = StiffnessFromModel(Model(R"(<text name="xstiff_law" data="matrix"/>
      <numeric name="xstiff_K" data="60 5 5 20"/>)").get());
  ASSERT_TRUE(matrix);
  EXPECT_EQ(ParamsOf<MatrixParams>(*matrix).K, (std::vector<std::vector<double>>{{60, 5}, {5, 20}}));
  const auto inertia = StiffnessFromModel(Model(R"(<text name="xstiff_law" data="scaled_inertia"/>
      <numeric name="xstiff_lambda" data="25"/><numeric name="xstiff_gravity_aware" data="1"/>)").get());
  ASSERT_TRUE(inertia);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(*inertia).lambda, 25);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(*inertia).mode, StiffnessMode::kFixed);
  EXPECT_TRUE(ParamsOf<ScaledInertiaParams>(*inertia).gravity_aware);
}

TEST_F(ModelCustomStiffness, MalformedOrMissingFieldsNameTheField) {
  const std::string inertia = R"(<text name="xstiff_law" data="scaled_inertia"/>)";
  EXPECT_EQ(Error(inertia), "<custom> numeric xstiff_lambda: missing; law scaled_inertia needs it (1/s²)");
  EXPECT_EQ(Error(inertia + R"(<numeric name="xstiff_lambda" data="5"/><text name="xstiff_mode" data="sometimes"/>)"),
            "<custom> text xstiff_mode: expected fixed | configuration, got 'sometimes'");
  EXPECT_EQ(Error(inertia + R"(<numeric name="xstiff_lambda" data="5 6"/>)"),
            "<custom> numeric xstiff_lambda: expected one value");
  EXPECT_EQ(Error(R"(<text name="xstiff_law" data="matrix"/><numeric name="xstiff_K" data="1 2 3"/>)"),
            "<custom> numeric xstiff_K: expected n² values (an n x n matrix, row by row), got 3");
  EXPECT_EQ(Error(R"(<text name="xstiff_law" data="springy"/>)"),
            "<custom> text xstiff_law: unknown stiffness law 'springy', expected none | diagonal | scaled_inertia | "
            "matrix | uncoupled_twin");
}

}  // namespace
}  // namespace xstiff
