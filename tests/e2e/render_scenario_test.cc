// The render: section, the Recording adapter and a run's pictures end to end: figures for
// every run, frames with --render, the compare layout, byte-identical output whatever --jobs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>

#include "model/model.h"
#include "batch/batch_runner.h"
#include "common/errors.h"
#include "render/png_io.h"
#include "render/recording_trajectory.h"
#include "output/run_renders.h"
#include "plot/paper_figure.h"
#include "render/video.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// Two short variants of Fig. 2 with a small, fast render section.
std::string TwoVariants(const std::string& render) {
  return "model: " + test::SourcePath("models/double_pendulum.xml") + R"(
duration: 0.5
gravity: false
initial: {q: [0, 0], qd: [3, -2]}
)" + render + R"(
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
)";
}

constexpr const char* kSmallRender =
    "render: {width: 320, height: 180, fps: 10, shadows: false,\n"
    "         camera: {lookat: [0, 0, -0.35], distance: 1.6, azimuth: 90, elevation: -5}}\n";

ScenarioFile LoadText(const std::string& name, const std::string& yaml) {
  const fs::path dir = test::TempDir("render_scn_" + name);
  test::WriteText(dir / (name + ".yaml"), yaml);
  return LoadScenarioFile((dir / (name + ".yaml")).string());
}

void ExpectLoadError(const std::string& name, const std::string& yaml, const std::string& pattern) {
  try {
    LoadText(name, yaml);
    ADD_FAILURE() << name << ": loaded, expected an error matching " << pattern;
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << name << ": " << e.what();
  }
}

// Every regular file under `root`, relative path → bytes.
std::map<std::string, std::string> Tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = test::ReadText(e.path());
  }
  return files;
}

TEST(RenderSection, DefaultsAndEveryKey) {
  const ScenarioFile plain = LoadText("plain", TwoVariants(""));
  EXPECT_FALSE(plain.variants[0].render.has_value());
  EXPECT_EQ(ResolvedScenarioYaml(plain.variants[0]).find("\nrender:"), std::string::npos);

  const ScenarioFile full = LoadText("full", TwoVariants(R"(render:
  fps: 25
  width: 640
  height: 360
  camera: {lookat: [0, 0, -0.3], distance: 1.5, azimuth: 80, elevation: -10}
  trace_site: ee
  shadows: false
  phase_panels: false
  layout: compare
  compare: [uncoupled, coupled]
)"));
  const RenderSpec& r = *full.variants[1].render;
  EXPECT_EQ(r.fps, 25);
  EXPECT_EQ(r.width, 640);
  EXPECT_EQ(r.height, 360);
  ASSERT_TRUE(r.free_camera.has_value());
  EXPECT_EQ(r.free_camera->lookat[2], -0.3);
  EXPECT_EQ(r.free_camera->azimuth, 80);
  EXPECT_FALSE(r.shadows);
  EXPECT_FALSE(r.phase_panels);
  EXPECT_EQ(r.layout, RenderLayout::kCompare);
  EXPECT_EQ(r.compare, (std::vector<std::string>{"uncoupled", "coupled"}));
  const std::string resolved = ResolvedScenarioYaml(full.variants[1]);
  EXPECT_NE(resolved.find("layout: compare"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("trace_site: ee"), std::string::npos) << resolved;

  const ScenarioFile defaults = LoadText("defaults", TwoVariants("render: {layout: compare}\n"));
  const RenderSpec& d = *defaults.variants[0].render;
  EXPECT_EQ(d.fps, 30);
  EXPECT_EQ(d.width, 1280);
  EXPECT_EQ(d.height, 720);
  EXPECT_EQ(d.trace_site, "ee");  // record.site
  EXPECT_EQ(d.compare, (std::vector<std::string>{"coupled", "uncoupled"}));
}

TEST(RenderSection, BadValuesFailWithLocationAndHowToFix) {
  ExpectLoadError("unknown", TwoVariants("render: {colour: red}\n"), R"(render \(variant coupled\)\.colour: unknown key; expected one of: fps)");
  ExpectLoadError("camera", TwoVariants("render: {camera: overhead}\n"), R"(render\.camera.*no camera 'overhead'.*free camera)");
  ExpectLoadError("free", TwoVariants("render: {camera: {distance: -1}}\n"), R"(render\.camera\.distance.*positive)");
  ExpectLoadError("site", TwoVariants("render: {trace_site: hand}\n"), R"(render\.trace_site.*hand)");
  ExpectLoadError("wide", TwoVariants("render: {width: 100000}\n"), R"(:\d+:\d+: render\.width.*16 to 8192)");
  ExpectLoadError("fps", TwoVariants("render: {fps: 0}\n"), R"(render\.fps.*positive)");
  ExpectLoadError("layout", TwoVariants("render: {layout: grid}\n"), R"(render\.layout)");
  ExpectLoadError("pair", TwoVariants("render: {layout: compare, compare: [coupled, fast]}\n"),
                  R"(render\.compare.*unknown variant 'fast'.*coupled, uncoupled)");
  ExpectLoadError("lonely", TwoVariants("render: {compare: [coupled, uncoupled]}\n"), R"(layout: compare)");
}

// render.panels: the joints that get a panel, kept as given and written back so the resolved
// scenario loads to the same spec; without the key the resolved text has none (unchanged).
TEST(RenderSection, PanelsNameTheJointsAndRoundTrip) {
  const ScenarioFile file = LoadText("panels", TwoVariants("render: {panels: [joint2]}\n"));
  EXPECT_EQ(file.variants[0].render->panels, (std::vector<std::string>{"joint2"}));
  const std::string resolved = ResolvedScenarioYaml(file.variants[0]);
  EXPECT_NE(resolved.find("panels: [joint2]"), std::string::npos) << resolved;
  const ScenarioFile again = LoadText("panels_again", resolved);
  EXPECT_EQ(again.variants[0].render->panels, (std::vector<std::string>{"joint2"}));
  EXPECT_EQ(ResolvedScenarioYaml(again.variants[0]), resolved);

  const ScenarioFile plain = LoadText("no_panels", TwoVariants("render: {fps: 10}\n"));
  EXPECT_TRUE(plain.variants[0].render->panels.empty());
  EXPECT_FALSE(std::regex_search(ResolvedScenarioYaml(plain.variants[0]), std::regex(R"(\spanels:)")));
  ExpectLoadError("panels_unknown", TwoVariants("render: {panels: [joint3]}\n"),
                  R"(render\.panels \(variant coupled\): unknown joint 'joint3'; expected one of: joint1, joint2)");
}

TEST(RenderAdapter, RecordingColumnsBecomeTheModelsState) {
  const ModelPtr m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
  Recording rec({"time", "q:joint1", "q:joint2", "qd:joint1", "qd:joint2", "E:kin"});
  for (int k = 0; k < 5; ++k) {
    const double row[] = {0.1 * k, 1.0 * k, 2.0 * k, 3.0 * k, 4.0 * k, 5.0};
    rec.Append(row);
  }
  const StateTrajectory traj = TrajectoryFromRecording(m.get(), rec);
  ASSERT_EQ(traj.Size(), 5u);
  EXPECT_EQ(traj.time[3], 0.1 * 3);
  EXPECT_EQ(traj.Qpos(4)[1], 8.0);
  EXPECT_EQ(traj.Qvel(2)[0], 6.0);
  const StateTrajectory few = Decimate(traj, 3);
  ASSERT_EQ(few.Size(), 3u);
  EXPECT_EQ(few.time.front(), 0.0);
  EXPECT_EQ(few.time.back(), traj.time.back());

  Recording other({"time", "q:shoulder", "qd:shoulder"});
  EXPECT_THROW(TrajectoryFromRecording(m.get(), other), InputError);
}

// The file's two runs batched with frames into a fresh folder `name` with `jobs` workers; both
// must pass.
fs::path RenderBatch(const ScenarioFile& file, const std::string& name, int jobs) {
  const fs::path out = test::TempDir(name);
  BatchOptions options;
  options.out_dir = out.string();
  options.jobs = jobs;
  options.render_frames = true;
  const BatchResult result = RunBatch({file}, AllRuns({file}), options);
  EXPECT_EQ(result.Failed(), 0) << result.rows[0].detail << result.rows[1].detail;
  return out;
}

// Figures for every run, the compare layout's frames, and the same bytes with 1 or 2 jobs and
// run after run.
TEST(RenderBatch, FiguresAndCompareFramesAreByteIdenticalWhateverTheJobs) {
  const ScenarioFile file = LoadText("cmp", TwoVariants(std::string(kSmallRender).insert(9, "layout: compare, ")));
  auto run = [&](const std::string& name, int jobs) { return RenderBatch(file, "render_batch_" + name, jobs); };
  const fs::path a = run("a", 1), b = run("b", 2), c = run("c", 1);
  const fs::path scenario = a / "cmp";
  for (const char* variant : {"coupled", "uncoupled"}) {
    for (const char* figure : {"phase_portrait.png", "ee_path.png", "timeseries.png"}) {
      const Image image = ReadPng((scenario / variant / figure).string());
      // the text width at the plot leaf's 2 PNG pixels a point (plot/paper_plot.cc kPngScale)
      EXPECT_EQ(image.width, std::lround(2 * kTextWidthPt)) << figure;
      EXPECT_FALSE(IsUniform(image)) << figure;
    }
    EXPECT_FALSE(fs::exists(scenario / variant / "frames")) << "compare layout draws no single frames";
  }
  EXPECT_TRUE(fs::exists(scenario / "phase_compare.png"));
  // 0.5 s at 10 fps: t = 0, 0.1, ..., 0.5
  for (int k = 0; k <= 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", k);
    const Image frame = ReadPng((scenario / "compare" / "frames" / name).string());
    EXPECT_EQ(frame.width, 320);
    EXPECT_EQ(frame.height, 180);
  }
  EXPECT_FALSE(fs::exists(scenario / "compare" / "frames" / "frame_00006.png"));

  const auto ta = Tree(a), tb = Tree(b), tc = Tree(c);
  EXPECT_EQ(ta.size(), tb.size());
  for (const auto& [path, bytes] : ta) {
    if (path.find(".png") == std::string::npos) continue;
    EXPECT_TRUE(tb.count(path) && tb.at(path) == bytes) << path << " differs between --jobs 1 and 2";
    EXPECT_TRUE(tc.count(path) && tc.at(path) == bytes) << path << " differs between two runs";
  }
}

// The single layout's frames (scene, panels and caption painted by the PNG workers) are the
// same bytes with 1 or 2 jobs.
TEST(RenderBatch, SingleFramesAreByteIdenticalWhateverTheJobs) {
  const ScenarioFile file = LoadText("single", TwoVariants(kSmallRender));
  auto run = [&](const std::string& name, int jobs) { return Tree(RenderBatch(file, "render_single_" + name, jobs)); };
  const auto one = run("a", 1), two = run("b", 2);
  size_t frames = 0;
  for (const auto& [path, bytes] : one) {
    if (path.find("/frames/frame_") == std::string::npos) continue;
    ++frames;
    EXPECT_TRUE(two.count(path) && two.at(path) == bytes) << path << " differs between --jobs 1 and 2";
  }
  EXPECT_EQ(frames, 12u) << "6 frames (0.5 s at 10 fps) for each of the two variants";
}

TEST(RenderCli, RenderWritesFramesAndVideoIsMadeOrExplained) {
  const fs::path dir = test::TempDir("render_cli");
  test::WriteText(dir / "one.yaml", TwoVariants(kSmallRender));
  const fs::path out = dir / "out";
  const test::CliResult r =
      test::RunCli("run " + (dir / "one.yaml").string() + " --variant coupled --video --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path variant = out / "one" / "coupled";
  EXPECT_TRUE(fs::exists(variant / "frames" / "frame_00005.png"));
  EXPECT_TRUE(fs::exists(variant / "timeseries.png"));
  if (FindOnPath("ffmpeg").empty()) {
    EXPECT_NE(r.output.find("ffmpeg is not installed"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(variant / "video.mp4"));
  } else {
    EXPECT_TRUE(fs::exists(variant / "video.mp4"));
  }
}

TEST(RenderCli, BrokenBackendOrUnwritableFolderIsAClearNonZeroExit) {
  const fs::path dir = test::TempDir("render_cli_bad");
  test::WriteText(dir / "one.yaml", TwoVariants(kSmallRender));
  const std::string file = (dir / "one.yaml").string();

  // frames (--render): a run's own three pictures need no GL (figures/run_pictures.h)
  setenv("XSTIFF_GL", "vulkan", 1);
  const test::CliResult gl = test::RunCli("run " + file + " --variant coupled --render --out " + (dir / "gl").string());
  unsetenv("XSTIFF_GL");
  EXPECT_NE(gl.exit_code, 0) << gl.output;
  EXPECT_TRUE(std::regex_search(gl.output, std::regex("XSTIFF_GL='vulkan'.*osmesa"))) << gl.output;

  // a regular file where the output folder should be: nothing can be created below it
  test::WriteText(dir / "blocked", "x");
  const test::CliResult blocked =
      test::RunCli("run " + file + " --variant coupled --render --out " + (dir / "blocked").string());
  EXPECT_NE(blocked.exit_code, 0) << blocked.output;
  EXPECT_TRUE(std::regex_search(blocked.output, std::regex("blocked"))) << blocked.output;
}

}  // namespace
}  // namespace xstiff
