// One video frame: the 3D scene of a view (or two views side by side), its phase-plot
// panels and a caption (time, variant), drawn headless and read back as an Image.
//
// Two layers. The 3D scene is MuJoCo's loop on the render thread: mjv_updateScene ->
// mjr_render, then one mjr_readPixels for the whole frame (rows bottom-up). The 2D layer
// (panels, caption: render/frame_overlay.h) is painted on the CPU after the read-back, and
// so is the row flip: a frame sequence hands both to its PNG workers, off the render thread.
#pragma once

#include <mujoco/mujoco.h>

#include "render/frame_overlay.h"
#include "render/image.h"
#include "render/render_context.h"
#include "render/render_view.h"

namespace xstiff {

class FrameRenderer {
 public:
  // Uploads m's meshes and textures; every view drawn must use m or a model with the same
  // geometry (checked). Throws std::runtime_error if no GL context or buffer can be made.
  FrameRenderer(const mjModel* m, const RenderSettings& settings);

  // `view` posed at time t (s) over the whole frame: the 3D scene drawn, the 2D layer noted.
  void Draw(RenderView& view, double t);
  // `left` and `right` at the same time t, each in its half of the frame.
  void DrawCompare(RenderView& left, RenderView& right, double t);
  // Reads the frame drawn last into `image` (resized if needed), flipped and with its 2D layer.
  void Read(Image& image);
  // Only the read-back (rows bottom-up); FinishFrame(Overlay(), image) completes it, on any
  // thread, while the views that were drawn are alive.
  void ReadBottomUp(Image& image) { context_.ReadFrameBottomUp(image); }
  const FrameOverlay& Overlay() const { return overlay_; }

  Image Render(RenderView& view, double t);
  Image RenderCompare(RenderView& left, RenderView& right, double t);

  // Viewports of the compare layout; the right half takes the odd pixel.
  mjrRect LeftHalf() const;
  mjrRect RightHalf() const;
  mjrRect Full() const { return context_.FullViewport(); }
  // Where `view`'s scene and panels land when drawn into `viewport` (for tests, projection).
  static ViewLayout Layout(const RenderView& view, const mjrRect& viewport) {
    return LayoutView(viewport, static_cast<int>(view.Joints().size()));
  }
  RenderContext& Context() { return context_; }

 private:
  void DrawView(RenderView& view, double t, const mjrRect& viewport);

  RenderContext context_;
  const mjModel* model_;
  FrameOverlay overlay_;  // the 2D layer of the frame drawn last
};

// Flips a frame read bottom-up and paints its 2D layer: what turns ReadBottomUp's pixels
// into the frame Read gives.
void FinishFrame(const FrameOverlay& overlay, Image& image);

}  // namespace xstiff
