// xstiff view (lib/viewer, docs/viewer.md): a hand-guided trial written as `run` writes a run
// and replayed by `run` to the same bytes; the window under Xvfb driven by a script of input
// events (a drag on the coupled Panda's end effector, a hold, a variant switch), with
// screenshots; no display: exit 2. (The input script's checks: tests/unit/viewer/viewer_test.cc.)
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstring>
#include <thread>

#include "common/errors.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "scenario/scenario.h"
#include "test_support.h"
#include "viewer/input_script.h"
#include "viewer/viewer_session.h"

extern "C" char** environ;

namespace xstiff {
namespace {

namespace fs = std::filesystem;

const std::string kPush = "scenarios/fig03_04_push.yaml";

std::vector<Scenario> PushVariants() { return LoadScenarioFile(test::SourcePath(kPush)).variants; }

// The bytes of a recorded trial's file and of the same file written by `run` of its scenario.yaml;
// the replay judges nothing (a trial carries no expectations: not the scripted push's).
void ExpectReplaysBitForBit(const fs::path& trial, const fs::path& out) {
  const test::CliResult r = test::RunCliBounded("run " + (trial / "scenario.yaml").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
  const fs::path replayed = out / trial.parent_path().filename() / trial.filename();
  for (const char* file : {"timeseries.csv", "metrics.json", "scenario.yaml", "hand.csv"}) {
    EXPECT_EQ(test::ReadText(trial / file), test::ReadText(replayed / file)) << trial / file;
  }
  EXPECT_NE(test::ReadText(trial / "metrics.json").find("\"expectations\": []"), std::string::npos);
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
  // the hand is named relative to the trial's own folder: no absolute path, no folder above it
  const std::string yaml = test::ReadText(first / "scenario.yaml");
  EXPECT_NE(yaml.find("file: hand.csv"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find(dir.string()), std::string::npos) << yaml;
  const std::string metrics = test::ReadText(first / "metrics.json");
  EXPECT_NE(metrics.find("hand takes hold"), std::string::npos);
  EXPECT_NE(metrics.find("hold joint2 grabs"), std::string::npos);
  EXPECT_NE(metrics.find("hold joint2 lets go"), std::string::npos);
  // the hand's force is in the f_ext columns, as a push's is
  EXPECT_NE(test::ReadText(first / "timeseries.csv").find("f_ext:x"), std::string::npos);
  ExpectReplaysBitForBit(first, dir / "replay");
  ExpectReplaysBitForBit(session.written()[1], dir / "replay");

  // the trial folder moved elsewhere still replays, to the same bytes
  const fs::path moved = dir / "elsewhere" / first.parent_path().filename() / first.filename();
  fs::create_directories(moved.parent_path());
  fs::rename(first, moved);
  ExpectReplaysBitForBit(moved, dir / "replay_moved");
}

// A slow frame (the window drew for half a second) costs frames, not simulated time: physics owes
// the time and steps it in the next Advances; only what is owed beyond kMaxLag is dropped, and
// then the session says it is behind.
TEST(Viewer, PhysicsCatchesUpAfterASlowFrameAndDropsOnlyBeyondTheLag) {
  ViewerSession session(PushVariants(), 0, "");
  const double dt = session.loop().scenario().timestep;
  session.Advance(0.5);
  for (int i = 0; i < 10000 && session.owes(); ++i) session.Advance(0);
  EXPECT_FALSE(session.owes());
  EXPECT_NEAR(session.session_time(), 0.5, dt + 1e-9);
  EXPECT_FALSE(session.pace().dropped());

  ViewerSession stalled(PushVariants(), 0, "");
  stalled.Advance(kMaxLag + 2);  // a stall of three seconds: two are dropped
  EXPECT_TRUE(stalled.pace().dropped());
  EXPECT_TRUE(stalled.behind());
  EXPECT_EQ(PaceText(stalled.pace(), 1).rfind("BEHIND", 0), 0u) << PaceText(stalled.pace(), 1);
  for (int i = 0; i < 10000 && stalled.owes(); ++i) stalled.Advance(0);
  EXPECT_NEAR(stalled.session_time(), kMaxLag, dt + 1e-9);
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

// Xvfb on a display it picks itself, for this test alone.
//   - -noreset: an X server whose last client leaves resets itself, and `xstiff view` is such
//     a client twice: it probes the display (glfwInit, glfwTerminate: viewer_window.cc,
//     DisplayProblem) and then opens its window with a second glfwInit. With the probe the only
//     client, the server reset between the two, and the window's connection could come while it
//     re-initialised: "X11: Failed to open display :0", seen under parallel ctest on a loaded
//     machine, where the reset takes longer. Without resets the server keeps accepting.
// ctest runs tests in parallel, and other suites on the machine may run their own servers, so
// nothing here assumes a number:
//   - Xvfb is spawned directly (no shell) with -displayfd on a pipe: it binds the first free
//     display and writes its number when it accepts connections; a generous limit guards a
//     server that never answers (a loaded machine took seconds);
//   - the number is used only once a connection to its socket succeeds, else the server is
//     stopped and another started (up to three), so the viewer never gets a display that
//     is not this test's;
//   - the server is stopped by its pid and waited for, so its lock file and socket are gone
//     before the test ends and a server started next (a rerun, another suite) cannot have its
//     fresh socket removed by this one's late clean-up.
class Xvfb {
 public:
  explicit Xvfb(const fs::path& log) {
    for (int attempt = 0; attempt < 3 && display_.empty(); ++attempt) Start(log);
  }
  ~Xvfb() { Stop(); }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;
  const std::string& display() const { return display_; }

 private:
  void Start(const fs::path& log) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    if (fds[1] != 3) {
      posix_spawn_file_actions_adddup2(&actions, fds[1], 3);
      posix_spawn_file_actions_addclose(&actions, fds[1]);
    }
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    char* argv[] = {const_cast<char*>("Xvfb"), const_cast<char*>("-displayfd"), const_cast<char*>("3"),
                    const_cast<char*>("-screen"), const_cast<char*>("0"), const_cast<char*>("1280x800x24"),
                    const_cast<char*>("-nolisten"), const_cast<char*>("tcp"), const_cast<char*>("-noreset"),
                    nullptr};
    const int spawned = posix_spawnp(&pid_, "Xvfb", &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (spawned != 0) {
      pid_ = -1;
      ::close(fds[0]);
      return;
    }
    // the number and a newline; 60 s is a guard against a server that hangs, not a measurement
    std::string text;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (text.find('\n') == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      pollfd p{fds[0], POLLIN, 0};
      if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
      char buffer[32];
      const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
      if (n <= 0) break;  // the server exited without a display
      text.append(buffer, static_cast<size_t>(n));
    }
    ::close(fds[0]);
    const std::string number = text.substr(0, text.find('\n'));
    if (!number.empty() && number.find_first_not_of("0123456789") == std::string::npos && Accepts(number)) {
      display_ = ":" + number;
    } else {
      Stop();
    }
  }

  // A connection to display `number`'s socket succeeds (Linux's abstract name, which Xlib tries
  // first, then the file).
  static bool Accepts(const std::string& number) {
    const std::string path = "/tmp/.X11-unix/X" + number;
    for (bool abstract : {true, false}) {
      const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
      if (fd < 0) return false;
      sockaddr_un address{};
      address.sun_family = AF_UNIX;
      const size_t offset = abstract ? 1 : 0;  // abstract: a NUL, then the path
      std::memcpy(address.sun_path + offset, path.c_str(), path.size());
      const socklen_t length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + offset + path.size());
      const bool connected = ::connect(fd, reinterpret_cast<sockaddr*>(&address), length) == 0;
      ::close(fd);
      if (connected) return true;
    }
    return false;
  }

  // SIGTERM, then SIGKILL if it is still there after 10 s; waited for either way
  void Stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 100 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (i == 99) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
      }
    }
    pid_ = -1;
  }

  pid_t pid_ = -1;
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
  const Xvfb xvfb(dir / "xvfb.log");
  ASSERT_FALSE(xvfb.display().empty()) << "no Xvfb display after three tries:\n" << test::ReadText(dir / "xvfb.log");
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
  // drawing and stepping measured apart, so a slow machine's report names which one cost
  EXPECT_NE(r.output.find("ms drawing each"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("s of stepping a simulated s"), std::string::npos) << r.output;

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
