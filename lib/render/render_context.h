// MuJoCo's GPU-side resources (mjrContext) on an offscreen buffer of a fixed frame size.
//
// The caller's model is never modified: the context keeps its own copy whose
// <visual><global offwidth offheight> are raised to the frame size before mjr_makeContext,
// because MuJoCo sizes its offscreen buffer from those fields (default 640x480) and a
// larger frame would otherwise be silently cropped.
#pragma once

#include <memory>

#include <mujoco/mujoco.h>

#include "render/gl_context.h"
#include "render/image.h"

namespace xstiff {

struct RenderSettings {
  int width = 1280;   // pixels
  int height = 720;   // pixels
  // Multisampling costs ~1.7x frame time on llvmpipe (22 vs 38 fps measured), so it is
  // off by default; 4 gives smooth edges for reference figures.
  int samples = 0;
  // Shadow map side; MuJoCo's default 4096 makes shadows dominate software rendering.
  int shadow_size = 2048;
  // mjtFontScale of MuJoCo's own text (mjr_figure, mjr_overlay: the still figures); video frames
  // write theirs with FreeType, scaled to the frame height (render/frame_overlay.h)
  int font_scale = mjFONTSCALE_150;
};

class RenderContext {
 public:
  // Uploads m's meshes, textures and fonts into the calling thread's GL context
  // (GlContext::ForThread, backend from XSTIFF_GL). Throws InputError for a frame size the
  // driver cannot allocate, RunError for a context that does not work.
  RenderContext(const mjModel* m, const RenderSettings& settings);
  ~RenderContext();
  RenderContext(const RenderContext&) = delete;
  RenderContext& operator=(const RenderContext&) = delete;

  const RenderSettings& Settings() const { return settings_; }
  const mjrContext* Con() const { return &con_; }
  mjrContext* Con() { return &con_; }
  const GlContext& Gl() const { return *gl_; }
  mjrRect FullViewport() const { return {0, 0, settings_.width, settings_.height}; }

  // Makes this context's GL context current and selects the offscreen buffer; every
  // drawing call sequence starts with it (another RenderContext may have been used since).
  void Bind();

  // Throws unless model `other` can be drawn with the resources uploaded from the first
  // model (same meshes, textures, height fields and skins), as in the compare layout.
  void CheckCompatible(const mjModel* other) const;

  // Reads the whole frame back into `image` (resized as needed), rows flipped top-down.
  void ReadFrame(Image& image);
  // The same without the flip: rows bottom-up as GL has them (FlipRows makes an Image of it),
  // so the flip can run off the render thread.
  void ReadFrameBottomUp(Image& image);

 private:
  RenderSettings settings_;
  std::shared_ptr<GlContext> gl_;  // the thread's context, shared with other renderers
  mjModel* model_ = nullptr;  // private copy with enlarged offscreen size
  mjrContext con_;
};

}  // namespace xstiff
