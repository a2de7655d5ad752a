// record.site may name a body: the `ee:x|y|z` columns then follow the body's frame origin
// (mjData.xpos). A model without sites records the same path as a site placed at that origin;
// a site wins a name it shares with a body; an unknown name lists both.
#include <string>

#include <gtest/gtest.h>

#include "common/errors.h"
#include "run/variant_outcome.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

// a double pendulum whose tip body `tip` sits at the end of link2; `site` is put into `tip`
std::string Pendulum(const std::string& site) {
  return R"(<mujoco>
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="link1"><joint name="joint1" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 -0.17" mass="5" diaginertia="0.0453 0.0453 0.002"/>
      <body name="link2" pos="0 0 -0.34"><joint name="joint2" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 -0.17" mass="4.6" diaginertia="0.0492 0.0492 0.002"/>
        <body name="tip" pos="0 0 -0.34"><inertial pos="0 0 0" mass="0.1" diaginertia="1e-4 1e-4 1e-4"/>)" +
         site + R"(</body>
      </body>
    </body>
  </worldbody>
</mujoco>
)";
}

Recording RunWith(const std::filesystem::path& dir, const std::string& name, const std::string& site,
                  const std::string& record_site) {
  test::WriteText(dir / (name + ".xml"), Pendulum(site));
  test::WriteText(dir / (name + ".yaml"), "model: " + name + ".xml\nduration: 1\ninitial: {q: [0.3, -0.2]}\n"
                                          "stiffness: {law: scaled_inertia, lambda: 50, q_ref: [0, 0]}\n"
                                          "record: {site: " + record_site + "}\n");
  const VariantOutcome o = RunVariant(LoadScenarioFile((dir / (name + ".yaml")).string()).variants.front());
  EXPECT_FALSE(o.run.diverged()) << o.run.reason;
  return o.run.recording;
}

TEST(RecordBody, ABodysOriginRecordsTheSamePathAsASiteThere) {
  const std::filesystem::path dir = test::TempDir("record_body");
  const Recording body = RunWith(dir, "no_site", "", "tip");
  const Recording site = RunWith(dir, "with_site", R"(<site name="ee" pos="0 0 0"/>)", "ee");
  ASSERT_EQ(body.rows(), site.rows());
  for (const char* c : {"ee:x", "ee:y", "ee:z"}) {
    ASSERT_GE(body.Find(c), 0) << c;
    EXPECT_EQ(body.Column(c), site.Column(c)) << c;  // the same numbers, bit for bit
  }
  EXPECT_EQ(body.columns(), site.columns());
  // the tip moved: the columns are not a constant
  EXPECT_GT((body.Column("ee:x").array() - body.Column("ee:x")[0]).abs().maxCoeff(), 1e-3);
}

TEST(RecordBody, ASiteWinsANameItSharesWithABody) {
  const std::filesystem::path dir = test::TempDir("record_body_shared");
  const Recording shared = RunWith(dir, "shared", R"(<site name="tip" pos="0.1 0 0"/>)", "tip");
  const Recording site = RunWith(dir, "offset", R"(<site name="ee" pos="0.1 0 0"/>)", "ee");
  EXPECT_EQ(shared.Column("ee:x"), site.Column("ee:x"));  // the site's point, 0.1 m off the origin
}

TEST(RecordBody, AnUnknownNameListsTheSitesAndTheBodies) {
  const std::filesystem::path dir = test::TempDir("record_body_unknown");
  test::WriteText(dir / "m.xml", Pendulum(R"(<site name="ee"/>)"));
  test::WriteText(dir / "s.yaml", "model: m.xml\nduration: 1\nstiffness: {law: diagonal, k: 50}\nrecord: {site: hand}\n");
  try {
    LoadScenarioFile((dir / "s.yaml").string());
    FAIL() << "loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("record.site"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown site 'hand'"), std::string::npos) << what;
    EXPECT_NE(what.find("no body of that name either"), std::string::npos) << what;
    EXPECT_NE(what.find("sites are: ee"), std::string::npos) << what;
    EXPECT_NE(what.find("link1, link2, tip"), std::string::npos) << what;
  }
}

// a virtual run (lib/virtual) and a throw's objective read a site: a body is refused at load,
// naming the run kind and the fix
TEST(RecordBody, AVirtualRunRefusesABodyAtLoad) {
  std::string text = test::ReadText(test::SourcePath("scenarios/fig03_04_push.yaml"));
  text.replace(text.find("model: ../models/panda.xml"), 26, "model: ../models/panda.xml\nrecord: {site: link7}");
  try {
    LoadScenarioText(text, test::SourcePath("scenarios/record_body_virtual.yaml"));  // never read
    FAIL() << "loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("record.site"), std::string::npos) << what;
    EXPECT_NE(what.find("'link7' is a body, not a site"), std::string::npos) << what;
    EXPECT_NE(what.find("a virtual run (virtual:) needs a site"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace xstiff
