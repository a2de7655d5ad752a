// Backend selection and the errors a user sees for a bad backend or frame size.
#include "render/gl_context.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <regex>
#include <vector>

#include "render_fixture.h"

extern "C" char** environ;

namespace xstiff {
namespace {

using RenderGlContextTest = RenderTest;

// Restores XSTIFF_GL whatever a test sets it to.
class EnvGuard {
 public:
  EnvGuard() {
    const char* v = std::getenv("XSTIFF_GL");
    had_ = v != nullptr;
    if (v) value_ = v;
  }
  ~EnvGuard() {
    if (had_) setenv("XSTIFF_GL", value_.c_str(), 1);
    else unsetenv("XSTIFF_GL");
  }

 private:
  bool had_ = false;
  std::string value_;
};

TEST_F(RenderGlContextTest, BackendComesFromXstiffGl) {
  EnvGuard guard;
  unsetenv("XSTIFF_GL");
  EXPECT_EQ(GlBackendFromEnv(), GlBackend::kOsmesa);
  setenv("XSTIFF_GL", "osmesa", 1);
  EXPECT_EQ(GlBackendFromEnv(), GlBackend::kOsmesa);
  setenv("XSTIFF_GL", "egl", 1);
  EXPECT_EQ(GlBackendFromEnv(), GlBackend::kEgl);
  setenv("XSTIFF_GL", "vulkan", 1);
  try {
    GlBackendFromEnv();
    ADD_FAILURE() << "unknown backend accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("XSTIFF_GL='vulkan'.*osmesa.*egl"))) << e.what();
  }
}

TEST_F(RenderGlContextTest, SecondBackendInOneProcessIsRefusedNamingTheVariable) {
  // the suite's renderer already committed this process to one backend
  const GlBackend used = renderer_->Context().Gl().Backend();
  const GlBackend other = used == GlBackend::kOsmesa ? GlBackend::kEgl : GlBackend::kOsmesa;
  try {
    GlContext::Create(other);
    ADD_FAILURE() << "second backend accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("XSTIFF_GL"))) << e.what();
  }
}

TEST_F(RenderGlContextTest, ContextDescribesARealRenderer) {
  EXPECT_FALSE(renderer_->Context().Gl().Description().empty());
  EXPECT_GE(renderer_->Context().Gl().MaxRenderbufferSize(), 1280);
}

TEST_F(RenderGlContextTest, TooLargeFrameIsAClearError) {
  RenderSettings settings;
  settings.width = 1 << 20;
  try {
    RenderContext context(model_, settings);
    ADD_FAILURE() << "oversized frame accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("exceeds the GL limit.*smaller"))) << e.what();
  }
}

TEST_F(RenderGlContextTest, ModelIsNotModifiedByRaisingTheOffscreenSize) {
  const int before = model_->vis.global.offwidth;
  RenderSettings settings;
  settings.width = 1600;
  settings.height = 900;
  RenderContext context(model_, settings);
  EXPECT_EQ(model_->vis.global.offwidth, before);
  EXPECT_GE(context.Con()->offWidth, 1600);
}

// Runs this test binary again with `env` added, only the child test selected; returns its
// exit status. A process commits to one backend, so the other one needs its own process.
int RunChild(const std::vector<std::string>& env) {
  std::vector<std::string> args = {"/proc/self/exe", "--gtest_filter=RenderGlContextTest.Child*"};
  std::vector<char*> argv, envp;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> all = env;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "XSTIFF_GL=", 10) != 0) all.push_back(*e);
  }
  for (std::string& e : all) envp.push_back(e.data());
  envp.push_back(nullptr);
  // the child's report would interleave with ours; its exit status is what counts
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, "/proc/self/exe", &quiet, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&quiet);
  if (spawned != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Only does something inside RunChild: renders a frame with the backend XSTIFF_GL names.
TEST_F(RenderGlContextTest, ChildRendersWithTheBackendItWasGiven) {
  if (!std::getenv("XSTIFF_RENDER_CHILD")) GTEST_SKIP() << "runs only as a child process";
  EXPECT_EQ(renderer_->Context().Gl().Backend(), GlBackendFromEnv());
  RenderView view(model_, StillAt(0.5, -0.7), PendulumView());
  const Image image = renderer_->Render(view, 0);
  const int site = CountIn(image, renderer_->Full(), [](auto c) { return SameHue(c, kSiteRgb); });
  EXPECT_GT(site, 20);
}

TEST_F(RenderGlContextTest, EglBackendRendersInItsOwnProcess) {
  if (void* egl = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL)) {
    dlclose(egl);
  } else {
    GTEST_SKIP() << "libEGL.so.1 not installed";
  }
  EXPECT_EQ(RunChild({"XSTIFF_GL=egl", "XSTIFF_RENDER_CHILD=1"}), 0);
  EXPECT_EQ(RunChild({"XSTIFF_GL=osmesa", "XSTIFF_RENDER_CHILD=1"}), 0);
  // the check can fail: a backend that does not exist makes the child fail
  EXPECT_NE(RunChild({"XSTIFF_GL=vulkan", "XSTIFF_RENDER_CHILD=1"}), 0);
}

}  // namespace
}  // namespace xstiff
