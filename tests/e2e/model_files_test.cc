// lib/model/model_files: the files an MJCF model is read from (what `batch --resume` hashes),
// read from disk. The includes named by a text: tests/unit/model/model_files_test.cc.
#include "model/model_files.h"

#include <gtest/gtest.h>

#include "model/model.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;


// The main file's folder anchors every include, also one inside an included file: MuJoCo
// itself loads the model, so a different reading of the paths would fail here.
TEST(ModelFiles, ReadsTheMainFileThenEveryIncludeRecursively) {
  const fs::path dir = test::TempDir("model_files");
  fs::create_directories(dir / "parts");
  test::WriteText(dir / "main.xml", R"(<mujoco model="m">
  <include file="parts/options.xml"/>
  <worldbody><include file="parts/body.xml"/></worldbody>
</mujoco>)");
  test::WriteText(dir / "parts" / "options.xml", R"(<mujoco><option timestep="0.002"/><include file="parts/defaults.xml"/></mujoco>)");
  test::WriteText(dir / "parts" / "defaults.xml", R"(<mujoco><default><geom size="0.05"/></default></mujoco>)");
  test::WriteText(dir / "parts" / "body.xml",
                  R"(<mujoco><body name="b"><joint name="j" type="hinge"/><geom type="sphere" mass="1"/></body></mujoco>)");
  const ModelPtr m = LoadModel((dir / "main.xml").string());
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);

  const std::vector<ModelFile> files = ReadModelFiles((dir / "main.xml").string());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].name, "main.xml");
  EXPECT_EQ(files[1].name, "parts/options.xml");
  EXPECT_EQ(files[2].name, "parts/defaults.xml");  // depth first: before the main file's next include
  EXPECT_EQ(files[3].name, "parts/body.xml");
  for (const ModelFile& f : files) {
    EXPECT_TRUE(f.found) << f.path;
    EXPECT_EQ(f.bytes, test::ReadText(f.path));
  }
}

TEST(ModelFiles, ListsAMissingIncludeAndAFileIncludedTwiceOnce) {
  const fs::path dir = test::TempDir("model_files_missing");
  test::WriteText(dir / "main.xml", R"(<mujoco><include file="main.xml"/><include file="gone.xml"/><include file="./gone.xml"/></mujoco>)");
  const std::vector<ModelFile> files = ReadModelFiles((dir / "main.xml").string());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_TRUE(files[0].found);
  EXPECT_EQ(files[1].name, "gone.xml");
  EXPECT_FALSE(files[1].found);
  EXPECT_TRUE(files[1].bytes.empty());
}

}  // namespace
}  // namespace xstiff
