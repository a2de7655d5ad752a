// Headless OpenGL context: the only place in xstiff that knows about OSMesa or EGL.
//
// MuJoCo's mjr_* functions draw with whatever GL context is current on the calling thread;
// this file makes one without an X server or a GPU. The backend is chosen by the
// environment variable XSTIFF_GL=osmesa|egl (default osmesa: software, always present on
// the testbed machines). A missing or broken backend throws std::runtime_error naming the
// variable, so a batch run fails with a message instead of a crash or a black image.
//
// Lifetime: one context per thread (ForThread), reused by every renderer on that thread and
// held in thread_local storage. Thread-storage objects are destroyed when their thread ends
// (a batch worker: when RunBatch joins it) or, for the main thread, at the start of exit(),
// before any static destructor or atexit handler runs ([basic.start.term]) -- so never after
// Mesa has torn itself down in its own atexit handler, which is what crashed the static
// destructor of the engine's first version.
#pragma once

#include <memory>
#include <string>

namespace xstiff {

enum class GlBackend { kOsmesa, kEgl };

// The backend named by XSTIFF_GL (unset or empty: osmesa); an unknown value throws.
GlBackend GlBackendFromEnv();
const char* GlBackendName(GlBackend backend);

// A GL context, current on the creating thread after creation. Not copyable; all rendering
// with it must stay on that thread. Several may coexist (a frame renderer and a figure
// renderer): MuJoCo draws into whichever is current, so callers MakeCurrent before drawing.
class GlContext {
 public:
  // Only one backend per process: MuJoCo resolves its GL function pointers through the
  // first platform library it finds, so mixing OSMesa and EGL in one process would draw
  // through the wrong one. A second backend throws.
  static std::unique_ptr<GlContext> Create(GlBackend backend);
  static std::unique_ptr<GlContext> CreateFromEnv() { return Create(GlBackendFromEnv()); }

  // The calling thread's context, created from XSTIFF_GL on first use. Renderers share it
  // (shared_ptr), so it outlives every renderer that uses it.
  static std::shared_ptr<GlContext> ForThread();
  // Drops this thread's reference now; the context goes when its last renderer does.
  static void ReleaseThread();

  // GlContext objects constructed and destroyed so far in this process, all threads (a
  // backend that failed to start counts in both). live() > 0 after every renderer and thread
  // is gone is a leak; `xstiff bench --load` reports it.
  struct Counts {
    long created = 0, destroyed = 0;
    long live() const { return created - destroyed; }
  };
  static Counts ProcessCounts();

  virtual ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Cheap when already current on this thread (the common case: one context per thread).
  void MakeCurrent();

  GlBackend Backend() const { return backend_; }
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Compatibility ...)".
  const std::string& Description() const { return description_; }
  // Largest renderbuffer side the driver allows; frames larger than this cannot be drawn.
  int MaxRenderbufferSize() const { return max_renderbuffer_size_; }

 protected:
  explicit GlContext(GlBackend backend);
  // Called by a backend once its context is current: description and limits.
  void InitializeState(void* (*get_proc)(const char*));
  virtual bool MakeCurrentImpl() = 0;

 private:
  GlBackend backend_;
  std::string description_;
  int max_renderbuffer_size_ = 0;
};

}  // namespace xstiff
