// One prepared model per run (scenario/scenario_model.h): the loader compiles it, every
// consumer of the run takes it, and `--resume` hashes exactly the bytes it was compiled from,
// meshes and textures included.
#include <gtest/gtest.h>

#include "batch/batch_runner.h"
#include "model/model.h"
#include "render/png_io.h"
#include "run/run_kinds.h"
#include "scenario/scenario_model.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// Two free-simulation variants that prepare their model alike and a throw: in a batch, in
// process and with their figures, no run loads its model again.
TEST(PreparedModel, NoRunOfABatchLoadsItsModelAgain) {
  const fs::path dir = test::TempDir("prepared_once");
  const std::string model = test::SourcePath("models/double_pendulum.xml");
  test::WriteText(dir / "free.yaml", "model: " + model + "\nduration: 0.2\ninitial: {q: [0.3, -0.2]}\n"
                                     "stiffness: {law: scaled_inertia, lambda: 50}\n"
                                     "variants: {a: {}, b: {stiffness: {law: diagonal, k: [10, 5]}}}\n");
  test::WriteText(dir / "throw.yaml", "model: " + model + "\ninitial: {q: [0, 0]}\n"
                                      "stiffness: {law: scaled_inertia, lambda: 10, mode: fixed}\n"
                                      "optimal_control: {T: 0.4, N: 5, theta_dot_max: 2, multistart: 2}\n");
  const ModelLoadCounts before_load = CountedModelLoads();
  const std::vector<ScenarioFile> files = {LoadScenarioFile((dir / "free.yaml").string()),
                                           LoadScenarioFile((dir / "throw.yaml").string())};
  const ModelLoadCounts loaded = CountedModelLoads();
  // the loader: each variant's model read to validate it, then once per distinct preparation
  // (a and b share one; the throw's has its motor actuators)
  EXPECT_EQ(loaded.loads - before_load.loads, 3 + 2);
  EXPECT_EQ(files[0].variants[0].prepared, files[0].variants[1].prepared);
  ASSERT_TRUE(files[1].variants[0].prepared);
  EXPECT_EQ(files[1].variants[0].prepared->get()->nu, 2);  // a motor per joint

  BatchOptions options;
  options.out_dir = (dir / "out").string();
  options.jobs = 1;  // in process: the counters see every consumer
  const BatchResult result = RunBatch(files, AllRuns(files), options);
  ASSERT_EQ(result.Failed(), 0) << BatchSummaryTable(result, 0);
  const ModelLoadCounts ran = CountedModelLoads();
  EXPECT_EQ(ran.loads, loaded.loads);        // run, replay, metrics, figures, comparison: the loader's model
  EXPECT_EQ(ran.compiles, loaded.compiles);
}

// A scenario changed after loading never runs on the model prepared for it before.
TEST(PreparedModel, AScenarioChangedAfterLoadingIsPreparedAgain) {
  const fs::path dir = test::TempDir("prepared_stale");
  test::WriteText(dir / "s.yaml", "model: " + test::SourcePath("models/double_pendulum.xml") +
                                      "\nduration: 0.1\ninitial: {q: [0.3, -0.2]}\nstiffness: {law: none}\n");
  Scenario s = LoadScenarioFile((dir / "s.yaml").string()).variants[0];
  ASSERT_TRUE(s.prepared);
  EXPECT_EQ(PreparedModelOf(s), s.prepared);
  s.timestep = 0.0005;
  const std::shared_ptr<const PreparedModel> again = PreparedModelOf(s);
  EXPECT_NE(again, s.prepared);
  EXPECT_EQ(again->get()->opt.timestep, 0.0005);
}

// `--resume` keys a run on every file MuJoCo compiled: editing the mesh or the texture runs it again.
TEST(PreparedModel, EditingAMeshOrATextureRunsAResumedRunAgain) {
  const fs::path dir = test::TempDir("prepared_resume_assets");
  fs::create_directories(dir / "assets");
  const std::string box = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";  // outward faces
  test::WriteText(dir / "assets" / "box.obj", box);
  Image texture(4, 4);
  WritePng((dir / "assets" / "skin.png").string(), texture, PngOptions::Figures());
  test::WriteText(dir / "arm.xml", R"(<mujoco><compiler meshdir="assets" texturedir="assets"/>
  <asset><mesh name="box" file="box.obj"/><texture name="skin" type="2d" file="skin.png"/>
    <material name="skin" texture="skin"/></asset>
  <worldbody><body name="link"><joint name="j1" type="hinge" axis="0 1 0"/>
    <geom type="mesh" mesh="box" material="skin" mass="1"/><site name="ee" pos="0.1 0 0"/></body></worldbody></mujoco>)");
  test::WriteText(dir / "s.yaml", "model: arm.xml\nduration: 0.1\ninitial: {q: [0.3]}\n"
                                  "stiffness: {law: diagonal, k: [10]}\nrecord: {site: ee}\n");
  const std::string run = "batch " + (dir / "s.yaml").string() + " --out " + (dir / "out").string() + " --jobs 1";
  ASSERT_EQ(test::RunCli(run).exit_code, 0);
  auto resumed = [&] {
    const test::CliResult r = test::RunCli(run + " --resume");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output.find("(resumed)") != std::string::npos;
  };
  EXPECT_TRUE(resumed());
  test::WriteText(dir / "assets" / "box.obj", box + "v 0.1 0.1 0.1\n");
  EXPECT_FALSE(resumed());  // the mesh changed: run again
  EXPECT_TRUE(resumed());
  texture.rgb[0] = 255;
  WritePng((dir / "assets" / "skin.png").string(), texture, PngOptions::Figures());
  EXPECT_FALSE(resumed());  // the texture changed
  EXPECT_TRUE(resumed());
}

}  // namespace
}  // namespace xstiff
