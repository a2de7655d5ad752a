// The compare layout refuses a second model with a mesh the renderer never uploaded (the model
// is written to a file for mj_loadXML). The rest of the frame: tests/unit/render/render_frame_test.cc.
#include "render/frame_renderer.h"

#include <cstdio>
#include <filesystem>

#include "render_fixture.h"

namespace xstiff {
namespace {

using RenderFrameTest = RenderTest;

TEST_F(RenderFrameTest, CompareRejectsADifferentModel) {
  // a model with a mesh the renderer never uploaded
  const ScopedFolder scoped("mesh_model");
  std::filesystem::create_directories(scoped.Path());
  const std::string path = scoped.Path() + "/with_mesh.xml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(R"(<mujoco><asset><mesh name="tet" vertex="0 0 0 1 0 0 0 1 0 0 0 1"/></asset>
    <worldbody><body><joint type="hinge" axis="0 1 0"/><joint type="hinge" axis="0 1 0"/>
    <geom type="mesh" mesh="tet"/><site name="ee"/></body></worldbody></mujoco>)", f);
  std::fclose(f);
  char error[1000] = "";
  mjModel* other = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(other, nullptr) << error;
  {
    RenderView left(model_, StillAt(0, 0), PendulumView());
    RenderView right(other, StillAt(0, 0), PendulumView());
    EXPECT_THROW(renderer_->RenderCompare(left, right, 0), std::runtime_error);
  }
  mj_deleteModel(other);
}

}  // namespace
}  // namespace xstiff
