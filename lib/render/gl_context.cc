// All GL context code of xstiff: OSMesa and EGL, loaded at run time.
//
// Both platform libraries are dlopen'ed RTLD_LOCAL rather than linked. MuJoCo 2.2.2 finds
// its GL entry points by looking for eglGetProcAddress, then OSMesaGetProcAddress, then
// glXGetProcAddressARB among the process's global symbols, and otherwise takes the first
// platform library in load order. Linking both (or linking one while using the other)
// would make MuJoCo resolve GL through the wrong library; loading only the chosen one
// keeps the choice unambiguous. The handles are never closed: MuJoCo keeps pointers into
// them for the life of the process.
#include "render/gl_context.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include "common/errors.h"

namespace xstiff {
namespace {

constexpr const char* kEnvVar = "XSTIFF_GL";

[[noreturn]] void Fail(GlBackend backend, const std::string& what) {
  throw RunError(
      std::string("cannot create a headless OpenGL context with ") + GlBackendName(backend) +
      ": " + what + ". Set " + kEnvVar + "=osmesa (software, needs libosmesa6) or " +
      kEnvVar + "=egl (needs libegl1 with a Mesa or GPU driver).");
}

// Opens the first library of `names` that exists; RTLD_LOCAL for the reason above.
void* OpenLibrary(GlBackend backend, const std::vector<const char*>& names) {
  std::string errors;
  for (const char* name : names) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
    errors += std::string(" ") + dlerror() + ";";
  }
  Fail(backend, "library not found:" + errors);
}

template <typename Fn>
Fn Symbol(GlBackend backend, void* library, const char* name) {
  void* symbol = dlsym(library, name);
  if (!symbol) Fail(backend, std::string("symbol ") + name + " missing");
  return reinterpret_cast<Fn>(symbol);
}

// The backend this process committed to (see GlContext::Create).
std::mutex process_backend_mutex;
std::optional<GlBackend> process_backend;

// GlContext objects constructed / destroyed (ProcessCounts).
std::atomic<long> contexts_created{0};
std::atomic<long> contexts_destroyed{0};

// The context current on this thread, so MakeCurrent can skip the driver call.
thread_local const GlContext* current_context = nullptr;

// The context ForThread hands out; destroyed with the thread (see gl_context.h).
thread_local std::shared_ptr<GlContext> thread_context;

//---------------------------------- OSMesa -------------------------------------------------

class OsmesaContext : public GlContext {
 public:
  OsmesaContext() : GlContext(GlBackend::kOsmesa) {
    void* lib = OpenLibrary(Backend(), {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"});
    auto create = Symbol<decltype(&OSMesaCreateContextAttribs)>(Backend(), lib,
                                                                 "OSMesaCreateContextAttribs");
    make_current_ = Symbol<decltype(&OSMesaMakeCurrent)>(Backend(), lib, "OSMesaMakeCurrent");
    destroy_ = Symbol<decltype(&OSMesaDestroyContext)>(Backend(), lib, "OSMesaDestroyContext");
    auto get_proc = Symbol<decltype(&OSMesaGetProcAddress)>(Backend(), lib, "OSMesaGetProcAddress");

    // compatibility profile: MuJoCo 2.2's renderer uses fixed-function GL 1.5
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                           0};
    context_ = create(attribs, nullptr);
    if (!context_) Fail(Backend(), "OSMesaCreateContextAttribs returned null");

    // MuJoCo draws into its own offscreen framebuffer object, so the window buffer OSMesa
    // requires can be tiny.
    if (!MakeCurrentImpl()) {
      destroy_(context_);
      Fail(Backend(), "OSMesaMakeCurrent failed");
    }
    InitializeState(reinterpret_cast<void* (*)(const char*)>(get_proc));
  }
  ~OsmesaContext() override { destroy_(context_); }

 private:
  bool MakeCurrentImpl() override {
    return make_current_(context_, window_.data(), GL_UNSIGNED_BYTE, kWindowSide, kWindowSide);
  }

  static constexpr int kWindowSide = 16;
  OSMesaContext context_ = nullptr;
  decltype(&OSMesaMakeCurrent) make_current_ = nullptr;
  decltype(&OSMesaDestroyContext) destroy_ = nullptr;
  std::vector<unsigned char> window_ = std::vector<unsigned char>(4 * kWindowSide * kWindowSide);
};

//---------------------------------- EGL ----------------------------------------------------

class EglContext : public GlContext {
 public:
  EglContext() : GlContext(GlBackend::kEgl) {
    void* lib = OpenLibrary(Backend(), {"libEGL.so.1", "libEGL.so"});
    auto get_proc = Symbol<decltype(&eglGetProcAddress)>(Backend(), lib, "eglGetProcAddress");
    auto query_string = Symbol<decltype(&eglQueryString)>(Backend(), lib, "eglQueryString");
    auto get_display = Symbol<decltype(&eglGetDisplay)>(Backend(), lib, "eglGetDisplay");
    auto initialize = Symbol<decltype(&eglInitialize)>(Backend(), lib, "eglInitialize");
    auto choose_config = Symbol<decltype(&eglChooseConfig)>(Backend(), lib, "eglChooseConfig");
    auto bind_api = Symbol<decltype(&eglBindAPI)>(Backend(), lib, "eglBindAPI");
    auto create_context = Symbol<decltype(&eglCreateContext)>(Backend(), lib, "eglCreateContext");
    make_current_ = Symbol<decltype(&eglMakeCurrent)>(Backend(), lib, "eglMakeCurrent");
    auto get_error = Symbol<decltype(&eglGetError)>(Backend(), lib, "eglGetError");
    destroy_ = Symbol<decltype(&eglDestroyContext)>(Backend(), lib, "eglDestroyContext");
    terminate_ = Symbol<decltype(&eglTerminate)>(Backend(), lib, "eglTerminate");
    auto error = [&](const char* call) {
      char code[16];
      std::snprintf(code, sizeof(code), "0x%04x", get_error());
      Fail(Backend(), std::string(call) + " failed (EGL error " + code + ")");
    };

    // without X or a render node, Mesa's surfaceless platform still gives a context
    const char* client_ext = query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        get_proc("eglGetPlatformDisplayEXT"));
    if (client_ext && std::string(client_ext).find("EGL_MESA_platform_surfaceless") !=
                          std::string::npos && get_platform_display) {
      display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    } else {
      display_ = get_display(EGL_DEFAULT_DISPLAY);
    }
    if (display_ == EGL_NO_DISPLAY) error("eglGetDisplay");
    if (!initialize(display_, nullptr, nullptr)) error("eglInitialize");

    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,     EGL_RED_SIZE,   8,
                                     EGL_GREEN_SIZE,      8,              EGL_BLUE_SIZE,
                                     8,                   EGL_DEPTH_SIZE, 24,
                                     EGL_STENCIL_SIZE,    8,              EGL_NONE};
    EGLConfig config;
    EGLint num_config = 0;
    if (!choose_config(display_, config_attribs, &config, 1, &num_config) || num_config < 1) {
      error("eglChooseConfig (no RGBA8 config with depth 24, stencil 8)");
    }
    if (!bind_api(EGL_OPENGL_API)) error("eglBindAPI(EGL_OPENGL_API)");
    // compatibility profile for MuJoCo's fixed-function renderer
    const EGLint context_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    context_ = create_context(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) error("eglCreateContext");
    // no surface: MuJoCo renders into its own framebuffer object
    if (!MakeCurrentImpl()) {
      error("eglMakeCurrent without a surface (needs EGL_KHR_surfaceless_context)");
    }
    InitializeState(reinterpret_cast<void* (*)(const char*)>(get_proc));
  }
  ~EglContext() override {
    destroy_(display_, context_);
    terminate_(display_);
  }

 private:
  bool MakeCurrentImpl() override {
    return make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  decltype(&eglMakeCurrent) make_current_ = nullptr;
  decltype(&eglDestroyContext) destroy_ = nullptr;
  decltype(&eglTerminate) terminate_ = nullptr;
};

}  // namespace

GlBackend GlBackendFromEnv() {
  const char* value = std::getenv(kEnvVar);
  std::string name = value ? value : "";
  if (name.empty() || name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  throw InputError(std::string(kEnvVar) + "='" + name +
                           "' is not a known GL backend; use " + kEnvVar + "=osmesa or " +
                           kEnvVar + "=egl (or leave it unset for osmesa).");
}

const char* GlBackendName(GlBackend backend) {
  return backend == GlBackend::kEgl ? "egl" : "osmesa";
}

std::unique_ptr<GlContext> GlContext::Create(GlBackend backend) {
  std::lock_guard<std::mutex> lock(process_backend_mutex);
  if (process_backend && *process_backend != backend) {
    throw RunError(std::string("this process already renders with ") +
                             GlBackendName(*process_backend) + "; it cannot switch to " +
                             GlBackendName(backend) + ". Pick one with " + kEnvVar + ".");
  }
  std::unique_ptr<GlContext> context;
  if (backend == GlBackend::kEgl) {
    context = std::make_unique<EglContext>();
  } else {
    context = std::make_unique<OsmesaContext>();
  }
  process_backend = backend;
  current_context = context.get();
  return context;
}

std::shared_ptr<GlContext> GlContext::ForThread() {
  if (!thread_context) thread_context = CreateFromEnv();
  return thread_context;
}

void GlContext::ReleaseThread() { thread_context.reset(); }

void GlContext::MakeCurrent() {
  if (current_context == this) return;
  if (!MakeCurrentImpl()) Fail(backend_, "making the context current failed");
  current_context = this;
}

GlContext::GlContext(GlBackend backend) : backend_(backend) { ++contexts_created; }

GlContext::~GlContext() {
  if (current_context == this) current_context = nullptr;
  ++contexts_destroyed;
}

GlContext::Counts GlContext::ProcessCounts() { return {contexts_created.load(), contexts_destroyed.load()}; }

void GlContext::InitializeState(void* (*get_proc)(const char*)) {
  using GetString = const GLubyte* (*)(GLenum);
  using GetIntegerv = void (*)(GLenum, GLint*);
  auto get_string = reinterpret_cast<GetString>(get_proc("glGetString"));
  auto get_integerv = reinterpret_cast<GetIntegerv>(get_proc("glGetIntegerv"));
  if (!get_string || !get_integerv) Fail(backend_, "glGetString/glGetIntegerv not resolvable");

  // a context that cannot name its renderer is broken; catching it here beats a black frame
  const GLubyte* renderer = get_string(GL_RENDERER);
  const GLubyte* version = get_string(GL_VERSION);
  if (!renderer || !version) Fail(backend_, "glGetString(GL_RENDERER) returned null");
  description_ = std::string(reinterpret_cast<const char*>(renderer)) + ", " +
                 reinterpret_cast<const char*>(version);

  GLint side = 0;
  get_integerv(0x84E8 /* GL_MAX_RENDERBUFFER_SIZE */, &side);
  if (side <= 0) Fail(backend_, "GL_MAX_RENDERBUFFER_SIZE unavailable (no framebuffer objects)");
  max_renderbuffer_size_ = side;
}

}  // namespace xstiff
