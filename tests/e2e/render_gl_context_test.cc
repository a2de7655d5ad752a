// Each GL backend renders in a process of its own: this test binary run again as a child per
// backend. Selection and errors in one process: tests/unit/render/render_gl_context_test.cc.
#include "render/gl_context.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "render_fixture.h"

extern "C" char** environ;

namespace xstiff {
namespace {

using RenderGlContextTest = RenderTest;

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
