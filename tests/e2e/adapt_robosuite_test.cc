// xstiff adapt on files shaped like robosuite's robot files (Jaco, Kinova3): no <default>, no
// <compiler>, actuators first, a visual mesh (group 1, no contacts) and a collision mesh per
// link. The fixtures are small files of our own with that structure. Issue 25, item 5: the
// display geoms adapt adds must load without a <default>; angles stay in MuJoCo's default unit.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cmath>
#include <regex>

#include "model/model.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// A two-link arm on a welded base, as robosuite writes its robots (no units set: degrees).
constexpr const char* kRobosuiteStyle = R"(<mujoco model="two_link">
    <actuator>
        <motor ctrllimited="true" ctrlrange="-80.0 80.0" joint="joint_1" name="torque_1"/>
        <motor ctrllimited="true" ctrlrange="-12.0 12.0" joint="joint_2" name="torque_2"/>
    </actuator>
    <asset>
        <mesh name="base" file="meshes/base.stl"/>
        <mesh name="link_1" file="meshes/link_1.stl"/>
        <mesh name="link_2" file="meshes/link_2.stl"/>
    </asset>
    <worldbody>
        <body name="base" pos="0 0 0">
            <inertial diaginertia="0 0 0" mass="0" pos="0 0 0"/>
            <body name="stand" pos="0 0 0">
                <inertial diaginertia="1 1 1" mass="40" pos="0 0 -0.3"/>
                <geom pos="0 0 -0.3" size="0.1 0.1 0.25" type="box" name="stand_col"/>
            </body>
            <geom type="mesh" contype="0" conaffinity="0" group="1" rgba="0 0 0 1" mesh="base"/>
            <geom type="mesh" rgba="0 0 0 1" mesh="base"/>
            <body name="link_1" pos="0 0 0.15">
                <inertial pos="0 0 0.1" mass="0.75" diaginertia="0.0015 0.0015 0.0006"/>
                <joint name="joint_1" pos="0 0 0" axis="0 0 1" limited="true" range="-6.28319 6.28319" damping="0.1"/>
                <geom type="mesh" contype="0" conaffinity="0" group="1" rgba="0 0 0 1" mesh="link_1"/>
                <geom type="mesh" rgba="0 0 0 1" mesh="link_1" name="link_1_collision"/>
                <body name="link_2" pos="0 0 0.2">
                    <inertial pos="0 0 0.1" mass="0.84" diaginertia="0.0025 0.0025 0.0004"/>
                    <joint name="joint_2" pos="0 0 0" axis="0 1 0" limited="true" range="0.820305 5.46288" damping="0.1"/>
                    <geom type="mesh" contype="0" conaffinity="0" group="1" rgba="1 1 1 1" mesh="link_2"/>
                    <geom type="mesh" rgba="1 1 1 1" mesh="link_2" name="link_2_collision"/>
                    <body name="right_hand" pos="0 0 0.2">
                        <site name="ee" pos="0 0 0" size="0.01" rgba="0 0 1 1" group="1"/>
                    </body>
                </body>
            </body>
        </body>
    </worldbody>
</mujoco>
)";

constexpr double kDegree = 3.14159265358979323846 / 180;

struct Adapted {
  test::CliResult cli;
  fs::path out;
};

Adapted AdaptText(const std::string& name, const std::string& xml, const std::string& flags = " --no-meshes") {
  const fs::path dir = test::TempDir("adapt_robosuite_" + name);
  test::WriteText(dir / "robot.xml", xml);
  Adapted a{test::RunCli("adapt " + (dir / "robot.xml").string() + " " + (dir / "out.xml").string() + flags),
            dir / "out.xml"};
  return a;
}

TEST(AdaptRobosuite, WithoutADefaultElementTheDisplayGeomsNameNoClass) {
  const Adapted a = AdaptText("no_default", kRobosuiteStyle);
  ASSERT_EQ(a.cli.exit_code, 0) << a.cli.output;
  const std::string out = test::ReadText(a.out);
  // MuJoCo 2.2.2 knows the class "main" only when a <default> exists
  EXPECT_EQ(out.find("class=\"main\""), std::string::npos) << out;
  EXPECT_NE(a.cli.output.find("<body name=\"link_1\">: add: display geoms"), std::string::npos) << a.cli.output;
  const ModelPtr m = LoadModel(a.out.string());
  EXPECT_EQ(m->nmesh, 0);
  EXPECT_EQ(m->njnt, 2);
  // each link shows: a display capsule in a group MuJoCo draws by default
  for (const char* body : {"link_1", "link_2"}) {
    const int b = mj_name2id(m.get(), mjOBJ_BODY, body);
    ASSERT_GE(b, 0) << body;
    int shown = 0;
    for (int g = 0; g < m->ngeom; ++g) shown += m->geom_bodyid[g] == b && m->geom_group[g] <= 2;
    EXPECT_GE(shown, 1) << body;
  }
}

// With a <default>, display geoms name the top-level class: a body's childclass (here one
// whose geoms are meshes in the hidden group 3) must not reach them.
TEST(AdaptRobosuite, WithADefaultTheDisplayGeomsEscapeTheChildclass) {
  const Adapted a = AdaptText("childclass", R"(<mujoco>
  <default>
    <default class="arm"><geom type="mesh" group="3"/></default>
  </default>
  <asset><mesh name="link" file="link.stl"/></asset>
  <worldbody>
    <body name="link" childclass="arm" pos="0 0 0.1">
      <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j" axis="0 1 0"/>
      <geom mesh="link"/>
      <body name="tip" pos="0 0 0.3"><inertial pos="0 0 0" mass="0.1" diaginertia="0.001 0.001 0.001"/><joint name="k" axis="0 1 0"/></body>
    </body>
  </worldbody>
</mujoco>)");
  ASSERT_EQ(a.cli.exit_code, 0) << a.cli.output;
  EXPECT_NE(test::ReadText(a.out).find("class=\"main\""), std::string::npos);
  const ModelPtr m = LoadModel(a.out.string());
  ASSERT_EQ(m->ngeom, 1);
  EXPECT_EQ(m->geom_type[0], mjGEOM_CAPSULE);
  EXPECT_EQ(m->geom_group[0], 1);
}

// No <compiler angle>: MuJoCo 2.2.2 and 3.x both read the ranges in degrees. The adapted file
// reads them so too, says the unit, and warns that they look like radians.
TEST(AdaptRobosuite, AnglesKeepTheUnitMujocoReadsAndRadianLookingRangesAreSaid) {
  const Adapted a = AdaptText("degrees", kRobosuiteStyle);
  ASSERT_EQ(a.cli.exit_code, 0) << a.cli.output;
  EXPECT_NE(test::ReadText(a.out).find("angle=\"degree\""), std::string::npos);
  EXPECT_TRUE(std::regex_search(a.cli.output, std::regex(R"(robot\.xml:\d+: <joint name="joint_1">: warn: .*look like radians)")))
      << a.cli.output;
  const ModelPtr m = LoadModel(a.out.string());
  EXPECT_NEAR(m->jnt_range[0], -6.28319 * kDegree, 1e-12);
  EXPECT_NEAR(m->jnt_range[3], 5.46288 * kDegree, 1e-12);

  // the author's unit, once set, is kept and nothing is said
  std::string radians = kRobosuiteStyle;
  radians.replace(radians.find("<actuator>"), 0, "<compiler angle=\"radian\"/>\n    ");
  const Adapted r = AdaptText("radians", radians);
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_EQ(r.cli.output.find("warn:"), std::string::npos) << r.cli.output;
  const ModelPtr mr = LoadModel(r.out.string());
  EXPECT_NEAR(mr->jnt_range[0], -6.28319, 1e-12);
  EXPECT_NEAR(mr->jnt_range[2], 0.820305, 1e-12);

  // ranges written in degrees: no warning
  std::string degrees = kRobosuiteStyle;
  degrees.replace(degrees.find("-6.28319 6.28319"), 16, "-170 170");
  degrees.replace(degrees.find("0.820305 5.46288"), 16, "47 313");
  const Adapted d = AdaptText("whole_degrees", degrees);
  ASSERT_EQ(d.cli.exit_code, 0) << d.cli.output;
  EXPECT_EQ(d.cli.output.find("warn:"), std::string::npos) << d.cli.output;
}

// An element of an included file is located in that file, not in the main one.
TEST(AdaptRobosuite, AnErrorInAnIncludedFileNamesThatFile) {
  const fs::path dir = test::TempDir("adapt_include_origin");
  test::WriteText(dir / "part.xml", "<mujoco>\n  <worldbody>\n    <body><joint/><geom size=\"0.1\" shinyness=\"2\"/></body>\n  </worldbody>\n</mujoco>\n");
  test::WriteText(dir / "main.xml", "<mujoco>\n  <include file=\"part.xml\"/>\n</mujoco>\n");
  const test::CliResult r = test::RunCli("adapt " + (dir / "main.xml").string() + " " + (dir / "out.xml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(part\.xml:3: <geom> attribute 'shinyness')"))) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out.xml"));
}

// When something adapt itself added does not load, the message says so and blames adapt, not a
// line of the user's file (here the file's default gives every geom a height field, which the
// display capsules inherit).
TEST(AdaptRobosuite, AFailureOfAdaptsOwnAdditionNamesAdapt) {
  const Adapted a = AdaptText("own_addition", R"(<mujoco>
  <asset><hfield name="h" nrow="4" ncol="4" size="1 1 0.1 0.1"/><mesh name="m" file="m.stl"/></asset>
  <default><geom hfield="h"/></default>
  <worldbody>
    <geom type="hfield"/>
    <body name="b" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>
      <joint name="j"/>
      <geom type="mesh" mesh="m"/>
    </body>
  </worldbody>
</mujoco>)");
  EXPECT_NE(a.cli.exit_code, 0) << a.cli.output;
  EXPECT_NE(a.cli.output.find("a display geom xstiff adapt adds to <body name=\"b\">"), std::string::npos) << a.cli.output;
  EXPECT_NE(a.cli.output.find("the fault is xstiff adapt's, not the model's"), std::string::npos) << a.cli.output;
  EXPECT_FALSE(fs::exists(a.out));
}

}  // namespace
}  // namespace xstiff
