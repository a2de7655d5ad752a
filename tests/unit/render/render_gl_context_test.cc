// Backend selection and the errors a user sees for a bad backend or frame size, in this
// process. The other backend in a child process: tests/e2e/render_gl_context_test.cc.
#include "render/gl_context.h"

#include <cstdlib>
#include <cstring>
#include <regex>
#include <vector>

#include "render_fixture.h"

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

}  // namespace
}  // namespace xstiff
