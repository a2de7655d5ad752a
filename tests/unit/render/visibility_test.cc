// Why a frame would show nothing of the model (render/visibility.h), from the scene MuJoCo
// builds (mjv_updateScene needs no GL context): geoms in hidden groups, transparent geoms, a
// camera that looks away. A model drawn as written is none of these.
#include "render/visibility.h"

#include <gtest/gtest.h>

#include <string>

#include "model/model.h"
#include "render/camera.h"

namespace xstiff {
namespace {

// A two-link arm on a world box; `link_attributes` go on both links' geoms.
std::string Arm(const std::string& link_attributes) {
  return R"(<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <geom name="floor_box" type="box" size="0.2 0.2 0.01" pos="0 0 -0.6"/>
    <body name="link1">
      <joint name="j1" axis="0 1 0"/>
      <inertial pos="0 0 -0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.02" )" +
         link_attributes + R"(/>
      <body name="link2" pos="0 0 -0.2">
        <joint name="j2" axis="0 1 0"/>
        <inertial pos="0 0 -0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.02" )" +
         link_attributes + R"(/>
      </body>
    </body>
  </worldbody>
</mujoco>)";
}

// The scene of model `xml` at q = 0, from MuJoCo's default options and free camera (or `spec`).
struct Scene {
  explicit Scene(const std::string& xml, const CameraSpec& spec = DefaultCamera{}) : m(LoadModelFromString(xml)) {
    d = MakeData(m.get());
    mj_forward(m.get(), d.get());
    mjv_defaultOption(&opt);
    SetupCamera(m.get(), spec, cam);
    mjv_defaultScene(&scn);
    mjv_makeScene(m.get(), &scn, 1000);
    mjv_updateScene(m.get(), d.get(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
  }
  ~Scene() { mjv_freeScene(&scn); }
  ModelPtr m;
  DataPtr d;
  mjvOption opt;
  mjvCamera cam;
  mjvScene scn;
};

constexpr mjrRect kViewport = {0, 0, 640, 480};

TEST(Visibility, AModelDrawnAsWrittenHasSomethingToDraw) {
  const Scene s(Arm(""));
  EXPECT_EQ(NothingToDraw(s.m.get(), s.opt, s.scn), "");
  EXPECT_EQ(NothingInView(s.scn, kViewport, 480), "");
}

// Menagerie's collision group 3 (iiwa14, UR5e without their meshes): a floor in view does not
// make the arm visible.
TEST(Visibility, GeomsOnlyInHiddenGroupsAreNamed) {
  const Scene s(Arm("group=\"3\""));
  const std::string why = NothingToDraw(s.m.get(), s.opt, s.scn);
  EXPECT_NE(why.find("no geom of the model's bodies is in a visible group: they are in group 3, and frames draw "
                     "groups 0, 1, 2"),
            std::string::npos)
      << why;
  EXPECT_EQ(why.find("XSTIFF_GL"), std::string::npos) << why;
  std::string two = Arm("group=\"4\"");
  two.replace(two.rfind("group=\"4\""), 9, "group=\"5\"");
  const Scene mixed(two);
  EXPECT_NE(NothingToDraw(mixed.m.get(), mixed.opt, mixed.scn).find("they are in group 4, 5"), std::string::npos);
}

TEST(Visibility, TransparentGeomsAreNamed) {
  const Scene s(Arm("rgba=\"1 0 0 0\""));
  const std::string why = NothingToDraw(s.m.get(), s.opt, s.scn);
  EXPECT_NE(why.find("is transparent (rgba alpha 0"), std::string::npos) << why;
  // one opaque link is enough
  std::string one = Arm("rgba=\"1 0 0 0\"");
  one.replace(one.rfind("rgba=\"1 0 0 0\""), 14, "rgba=\"1 0 0 1\"");
  const Scene some(one);
  EXPECT_EQ(NothingToDraw(some.m.get(), some.opt, some.scn), "");
}

TEST(Visibility, ACameraThatLooksAwaySeesNothing) {
  FreeCamera away;
  away.lookat[1] = -50;  // 50 m from the arm, looking further away from it (along -y)
  away.azimuth = -90;
  away.distance = 1;
  const Scene s(Arm(""), away);
  EXPECT_EQ(NothingToDraw(s.m.get(), s.opt, s.scn), "") << "the geoms are there, only out of view";
  const std::string why = NothingInView(s.scn, kViewport, 480);
  EXPECT_NE(why.find("the camera sees nothing"), std::string::npos) << why;
  FreeCamera toward;
  toward.distance = 2;
  const Scene seen(Arm(""), toward);
  EXPECT_EQ(NothingInView(seen.scn, kViewport, 480), "");
}

TEST(Visibility, AModelWithoutGeomsHasNothingToDraw) {
  const Scene s(R"(<mujoco><worldbody><body><joint/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/></body></worldbody></mujoco>)");
  EXPECT_EQ(NothingToDraw(s.m.get(), s.opt, s.scn), "the model has no geom to draw");
}

}  // namespace
}  // namespace xstiff
