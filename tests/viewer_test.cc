// xstiff view (lib/viewer, docs/viewer.md): a hand-guided trial written as `run` writes a run
// and replayed by `run` to the same bytes; the window under Xvfb driven by a script of input
// events (a drag on the coupled Panda's end effector, a hold, a variant switch), with
// screenshots; no display: exit 2.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "common/errors.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "scenario/scenario.h"
#include "test_support.h"
#include "viewer/input_script.h"
#include "viewer/viewer_session.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

const std::string kPush = "scenarios/fig03_04_push.yaml";

std::vector<Scenario> PushVariants() { return LoadScenarioFile(test::SourcePath(kPush)).variants; }

// The bytes of a recorded trial's file and of the same file written by `run` of its scenario.yaml.
void ExpectReplaysBitForBit(const fs::path& trial, const fs::path& out) {
  const test::CliResult r = test::RunCliBounded("run " + (trial / "scenario.yaml").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path replayed = out / trial.parent_path().filename() / trial.filename();
  for (const char* file : {"timeseries.csv", "metrics.json", "scenario.yaml"}) {
    EXPECT_EQ(test::ReadText(trial / file), test::ReadText(replayed / file)) << trial / file;
  }
}

TEST(Viewer, AHandGuidedTrialIsARunThatRunReplaysToTheSameBytes) {
  // the session without a window: a drag on the end effector's body, a hold, a switch
  const fs::path dir = test::TempDir("viewer_session");
  ViewerSession session(PushVariants(), 0, (dir / "rec").string());
  const mjModel* m = session.loop().model();
  const int ee_body = m->site_bodyid[mj_name2id(m, mjOBJ_SITE, "ee")];
  for (int k = 0; k < 400; ++k) session.StepOnce();
  const Eigen::Vector3d target(session.loop().data()->xpos[3 * ee_body] + 0.05, session.loop().data()->xpos[3 * ee_body + 1],
                               session.loop().data()->xpos[3 * ee_body + 2]);
  ASSERT_TRUE(session.hand().Grab(m, ee_body, Eigen::Vector3d::Zero(), target));
  for (int k = 0; k < 300; ++k) session.StepOnce();
  session.hand().Release();
  session.ToggleHold(mj_name2id(m, mjOBJ_BODY, "link2"));  // joint2, the Figs. 7-8 hold
  for (int k = 0; k < 400; ++k) session.StepOnce();
  EXPECT_EQ(session.held_joint(), "joint2");
  session.ToggleHold(-1);  // let go
  for (int k = 0; k < 200; ++k) session.StepOnce();
  session.SwitchVariant(1);
  for (int k = 0; k < 300; ++k) session.StepOnce();
  session.Finish();
  ASSERT_EQ(session.written().size(), 2u);
  EXPECT_TRUE(session.not_written().empty());

  const fs::path first = session.written()[0];
  const std::string metrics = test::ReadText(first / "metrics.json");
  EXPECT_NE(metrics.find("hand takes hold"), std::string::npos);
  EXPECT_NE(metrics.find("hold joint2 grabs"), std::string::npos);
  EXPECT_NE(metrics.find("hold joint2 lets go"), std::string::npos);
  // the hand's force is in the f_ext columns, as a push's is
  EXPECT_NE(test::ReadText(first / "timeseries.csv").find("f_ext:x"), std::string::npos);
  ExpectReplaysBitForBit(first, dir / "replay");
  ExpectReplaysBitForBit(session.written()[1], dir / "replay");
}

TEST(Viewer, ScriptLinesAreCheckedWithTheirPlace) {
  auto error = [](const std::string& text) {
    try {
      ParseInputScript(text, "s.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("# a comment\n0.1 press 10 20\n0.2 move 11 20\n0.3 release\n0.3 key v\n1 screenshot a.png\n2 quit\n"), "");
  EXPECT_EQ(error("0.5 kick 1 2\n"), "s.txt:1:5: script: unknown action 'kick'; expected one of: press, move, release, rpress, "
                                     "rrelease, key, screenshot, quit");
  EXPECT_EQ(error("1 press 10\n"), "s.txt:1:11: script: 'press' takes 2 argument(s): X Y (pixels)");
  EXPECT_EQ(error("1 key w\n"), "s.txt:1:7: script: unknown key 'w'; expected one of: space, s, r, v, h, p, n, q, escape, "
                                "1, 2, 3, 4, 5, 6, 7, 8, 9");
  EXPECT_EQ(error("1 quit\n0.5 quit\n"), "s.txt:2:1: script: times must not decrease");
  EXPECT_EQ(error("x quit\n"), "s.txt:1:1: script: expected a time (s), got 'x'");
}

TEST(Viewer, WithoutADisplayItSaysSoAndPointsToRunRender) {
  const test::CliResult r =
      test::RunShell("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(XSTIFF_CLI) + " view " + test::SourcePath(kPush) + " 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("needs a display"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--render"), std::string::npos) << r.output;
  // a run kind it cannot show is bad input too
  const test::CliResult free = test::RunCli("view " + test::SourcePath("scenarios/fig02_free_oscillation.yaml"));
  EXPECT_EQ(free.exit_code, 2) << free.output;
  EXPECT_NE(free.output.find("virtual-coupling"), std::string::npos) << free.output;
}

// Xvfb on a display it picks itself (-displayfd), stopped by its pid.
class Xvfb {
 public:
  explicit Xvfb(const fs::path& dir) {
    const fs::path number = dir / "display";
    const test::CliResult r = test::RunShell("Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>" + number.string() +
                                             " >" + (dir / "xvfb.log").string() + " 2>&1 & echo $!");
    pid_ = std::atoi(r.output.c_str());
    for (int i = 0; i < 100 && display_.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      std::string text = fs::exists(number) ? test::ReadText(number) : "";
      if (!text.empty() && text.back() == '\n') display_ = ":" + text.substr(0, text.size() - 1);
    }
  }
  ~Xvfb() {
    if (pid_ > 0) ::kill(pid_, SIGTERM);
  }
  const std::string& display() const { return display_; }

 private:
  int pid_ = -1;
  std::string display_;
};

// Where the ee site and link2 (the shoulder capsule joint2 turns) of the push
// scenario's start are drawn in the viewer's 960x540 window: its default free camera, the
// projection mjr_render uses (render/camera.h).
std::pair<PixelPoint, PixelPoint> StartPixels() {
  const Scenario s = PushVariants().at(0);
  ModelPtr model = LoadModel(test::SourcePath("models/panda.xml"));
  mjModel* m = model.get();
  mjData* d = mj_makeData(m);
  mju_copy(d->qpos, s.initial.q.data(), m->nq);
  mj_forward(m, d);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m, &scn, 2000);
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  mjv_defaultFreeCamera(m, &cam);
  mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
  const PixelPoint ee = ProjectToPixel(scn, {0, 0, 960, 540}, 540, d->site_xpos + 3 * mj_name2id(m, mjOBJ_SITE, "ee"));
  const PixelPoint shoulder = ProjectToPixel(scn, {0, 0, 960, 540}, 540, d->xpos + 3 * mj_name2id(m, mjOBJ_BODY, "link2"));
  mjv_freeScene(&scn);
  mj_deleteData(d);
  return {ee, shoulder};
}

TEST(Viewer, UnderXvfbAScriptedPersonDragsHoldsSwitchesAndTheTrialReplays) {
  if (test::RunShell("command -v Xvfb >/dev/null 2>&1").exit_code != 0) {
    GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb): the window cannot be tested here";
  }
  const fs::path dir = test::TempDir("viewer_xvfb");
  const Xvfb xvfb(dir);
  ASSERT_FALSE(xvfb.display().empty()) << test::ReadText(dir / "xvfb.log");
  const auto [ee, shoulder] = StartPixels();
  ASSERT_TRUE(ee.visible && shoulder.visible);
  // seconds of the session's simulated time: hold joint2, drag the end effector, let go of
  // both, switch to the uncoupled variant
  char script[1024];
  std::snprintf(script, sizeof script,
                "0.05 screenshot start.png\n0.06 move %.0f %.0f\n0.06 key h\n"
                "0.1 press %.0f %.0f\n0.15 move %.0f %.0f\n0.6 release\n0.65 screenshot drag.png\n"
                "0.9 key h\n1.3 key v\n1.7 screenshot switched.png\n1.9 quit\n",
                shoulder.x, shoulder.y, ee.x, ee.y, ee.x + 4, ee.y + 1);
  test::WriteText(dir / "script.txt", script);
  const test::CliResult r = test::RunShell("DISPLAY=" + xvfb.display() + " timeout -k 5 120 " + std::string(XSTIFF_CLI) +
                                           " view " + test::SourcePath(kPush) + " --record " + (dir / "rec").string() +
                                           " --script " + (dir / "script.txt").string() + " 2>&1 </dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("real-time factor"), std::string::npos) << r.output;

  // the screenshots: the window's size, something drawn, and the drag moved the arm
  std::vector<Image> shots;
  for (const char* name : {"start.png", "drag.png", "switched.png"}) {
    shots.push_back(ReadPng((dir / name).string()));
    EXPECT_EQ(shots.back().width, 960);
    EXPECT_EQ(shots.back().height, 540);
    EXPECT_FALSE(IsUniform(shots.back())) << name;
  }
  EXPECT_FALSE(shots[0] == shots[1]);

  // the drag grabbed the end effector's body; the hold and the switch were trials' events
  const fs::path coupled = dir / "rec/fig03_04_push/coupled-trial1", uncoupled = dir / "rec/fig03_04_push/uncoupled-trial2";
  const std::string hand = test::ReadText(coupled / "hand.csv");
  EXPECT_NE(hand.find(",link7,"), std::string::npos) << hand.substr(0, 400);
  const std::string metrics = test::ReadText(coupled / "metrics.json");
  EXPECT_NE(metrics.find("hand takes hold"), std::string::npos);
  EXPECT_NE(metrics.find("hold joint2 grabs"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("hold joint2 lets go"), std::string::npos) << metrics;
  EXPECT_TRUE(fs::exists(uncoupled / "metrics.json"));
  ExpectReplaysBitForBit(coupled, dir / "replay");
  ExpectReplaysBitForBit(uncoupled, dir / "replay");
}

}  // namespace
}  // namespace xstiff
