// The files an MJCF model is compiled from (model/mjcf_files.h ReadMjcfFiles, the one include
// walker) are what `batch --resume` hashes (output/provenance.h InputsHash): the same bytes.
#include <gtest/gtest.h>

#include "model/mjcf_files.h"
#include "model/model.h"
#include "output/provenance.h"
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
  const CompiledModel c = CompileModelFile((dir / "main.xml").string());
  EXPECT_DOUBLE_EQ(c.model->opt.timestep, 0.002);
  ASSERT_EQ(c.files.size(), 4u);
  EXPECT_EQ(c.files[0].path, (dir / "main.xml").string());
  EXPECT_EQ(c.files[1].path, (dir / "parts/options.xml").string());
  EXPECT_EQ(c.files[2].path, (dir / "parts/defaults.xml").string());  // depth first: before the main file's next include
  EXPECT_EQ(c.files[3].path, (dir / "parts/body.xml").string());
  for (const MjcfFile& f : c.files) EXPECT_EQ(f.bytes, test::ReadText(f.path));
}

// Every file MuJoCo compiles counts, each by its name from the model's folder, and nothing
// else: where the tree lies does not change the hash, an edit of any file does.
TEST(ModelFiles, TheInputsHashCoversEveryCompiledFileAndNotTheFolder) {
  auto tree = [](const fs::path& dir, const std::string& mesh_text) {
    fs::create_directories(dir / "assets");
    test::WriteText(dir / "main.xml", R"(<mujoco><compiler meshdir="assets"/><Include file="part.xml"/>
  <asset><mesh name="m" file="box.obj"/></asset>
  <worldbody><body><joint name="j" type="hinge"/><geom type="mesh" mesh="m" mass="1"/></body></worldbody></mujoco>)");
    test::WriteText(dir / "part.xml", R"(<mujoco><option timestep="0.002"/></mujoco>)");
    test::WriteText(dir / "assets" / "box.obj", mesh_text);
    return ReadMjcfFiles((dir / "main.xml").string());
  };
  const std::string box = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  const std::vector<MjcfFile> a = tree(test::TempDir("hash_a"), box);
  ASSERT_EQ(a.size(), 3u);  // the model, the include (any case: MuJoCo's is), the mesh
  EXPECT_EQ(InputsHash(a), InputsHash(tree(test::TempDir("hash_b"), box)));
  EXPECT_NE(InputsHash(a), InputsHash(tree(test::TempDir("hash_c"), box + "v 1 1 1\n")));
  EXPECT_NE(InputsHash(a), InputsHash(a, "0.0.0-other"));
}

}  // namespace
}  // namespace xstiff
