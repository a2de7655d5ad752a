// One video frame: the 3D scene of a view (or two views side by side), its phase-plot
// panels and a time label, drawn headless and read back as an Image.
//
// The loop per view is MuJoCo's: mjv_updateScene -> mjr_render -> mjr_figure / mjr_overlay,
// then one mjr_readPixels for the whole frame (rows come back bottom-up and are flipped).
#pragma once

#include <memory>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/render_context.h"
#include "render/render_view.h"

namespace xstiff {

class FrameRenderer {
 public:
  // Uploads m's meshes and textures; every view drawn must use m or a model with the same
  // geometry (checked). Throws std::runtime_error if no GL context or buffer can be made.
  FrameRenderer(const mjModel* m, const RenderSettings& settings);

  // `view` posed at time t (s) over the whole frame.
  void Draw(RenderView& view, double t);
  // `left` and `right` at the same time t, each in its half of the frame.
  void DrawCompare(RenderView& left, RenderView& right, double t);
  // Reads the frame drawn last into `image` (resized if needed).
  void Read(Image& image) { context_.ReadFrame(image); }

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
  std::unique_ptr<mjvFigure> figure_;  // reused for every panel
};

}  // namespace xstiff
