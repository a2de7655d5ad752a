// What xstiff adapt --no-meshes leaves or adds is visible by default (issue 25, items 5 and 8):
// MuJoCo's default view draws geom groups 0, 1 and 2, and Menagerie keeps its collision geoms
// in group 3, so iiwa14 and UR5e without their meshes drew nothing. Every body with a geom now
// shows one, in MuJoCo's default view and in xstiff's frames.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <set>

#include "adapt/mjcf_adapt.h"
#include "model/model.h"
#include "output/run_renders.h"
#include "render/frame_renderer.h"
#include "render/state_trajectory.h"
#include "render/visibility.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

struct Arm {
  const char* folder;
  const char* file;
};
const Arm kArms[] = {{"kuka_iiwa_14", "iiwa14"},
                     {"franka_emika_panda", "panda"},
                     {"kinova_gen3", "gen3"},
                     {"universal_robots_ur5e", "ur5e"}};

ModelPtr AdaptedArm(const Arm& arm) {
  const fs::path out = test::TempDir(std::string("adapt_visible_") + arm.file) / "adapted.xml";
  AdaptOptions options;
  options.no_meshes = true;
  options.out_path = out.string();
  test::WriteText(out, AdaptMjcf(test::SourcePath(std::string("tests/menagerie/") + arm.folder + "/" + arm.file + ".xml"),
                                 options)
                           .xml);
  return LoadModel(out.string());
}

// drawn by MuJoCo's default options: a group 0-2 geom that is not fully transparent
bool Drawn(const mjModel* m, int g) {
  const float alpha = m->geom_matid[g] >= 0 && m->geom_rgba[4 * g + 3] == 1 ? m->mat_rgba[4 * m->geom_matid[g] + 3]
                                                                            : m->geom_rgba[4 * g + 3];
  return m->geom_group[g] >= 0 && m->geom_group[g] <= 2 && alpha > 0;
}

TEST(AdaptVisibility, EveryBodyWithAGeomShowsOneInMujocosDefaultView) {
  for (const Arm& arm : kArms) {
    const ModelPtr m = AdaptedArm(arm);
    std::set<int> with_geoms, shown;
    for (int g = 0; g < m->ngeom; ++g) {
      with_geoms.insert(m->geom_bodyid[g]);
      if (Drawn(m.get(), g)) shown.insert(m->geom_bodyid[g]);
    }
    for (int b : with_geoms) {
      EXPECT_TRUE(shown.count(b)) << arm.file << ": body " << mj_id2name(m.get(), mjOBJ_BODY, b) << " draws nothing";
    }
    // the scene MuJoCo builds from the default options holds the arm
    DataPtr d = MakeData(m.get());
    mj_forward(m.get(), d.get());
    mjvOption opt;
    mjv_defaultOption(&opt);
    mjvCamera cam;
    mjv_defaultFreeCamera(m.get(), &cam);
    mjvScene scn;
    mjv_defaultScene(&scn);
    mjv_makeScene(m.get(), &scn, m->ngeom + 500);
    mjv_updateScene(m.get(), d.get(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
    EXPECT_EQ(NothingToDraw(m.get(), opt, scn), "") << arm.file;
    mjv_freeScene(&scn);
  }
}

// iiwa14's bodies keep only their collision spheres (group 3): they move to group 1 and keep
// their contacts; nothing else about the model changes (the masses stay the inertials').
TEST(AdaptVisibility, HiddenCollisionGeomsMoveToAVisibleGroupAndKeepTheirContacts) {
  const ModelPtr m = AdaptedArm(kArms[0]);
  int spheres = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_SPHERE) continue;
    ++spheres;
    EXPECT_EQ(m->geom_group[g], 1);
    EXPECT_NE(m->geom_contype[g] | m->geom_conaffinity[g], 0) << "a collision geom keeps colliding";
  }
  EXPECT_GT(spheres, 30);
  const std::string text = test::ReadText(test::SourcePath("models/menagerie/iiwa14.xml"));
  EXPECT_NE(text.find("geom(s) from group 3 to group 1"), std::string::npos) << "the committed model says so";
}

// A frame of the adapted UR5e (its arm was invisible): the arm's pixels differ from the
// background, and the blank-frame checks find nothing to say.
TEST(AdaptVisibility, TheAdaptedUr5eDrawsItsArm) {
  const ModelPtr m = AdaptedArm(kArms[3]);
  StateTrajectory traj;
  traj.nq = m->nq;
  traj.nv = m->nv;
  std::vector<double> q(m->nq, 0.0), qd(m->nv, 0.0);
  const double home[6] = {-1.5708, -1.5708, 1.5708, -1.5708, -1.5708, 0};
  for (int i = 0; i < m->nq && i < 6; ++i) q[i] = home[i];
  traj.Append(0, q.data(), qd.data());
  {
    RenderSettings settings;
    settings.width = 320;
    settings.height = 240;
    FrameRenderer renderer(m.get(), settings);
    ViewOptions options;
    options.phase_panels = false;
    options.time_label = false;
    options.shadows = false;
    RenderView view(m.get(), traj, options);
    const Image image = renderer.Render(view, 0);
    EXPECT_EQ(NothingToDraw(m.get(), view.Opt(), view.Scene()), "");
    EXPECT_EQ(NothingInView(view.Scene(), renderer.Full(), settings.height), "");
    // the background is the corner's colour; the arm covers a good share of the frame
    const auto corner = image.At(0, 0);
    int other = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) other += image.At(x, y) != corner;
    }
    EXPECT_GT(other, image.width * image.height / 50) << "the arm is drawn";
  }
  ReleaseThreadRenderers();
}

}  // namespace
}  // namespace xstiff
