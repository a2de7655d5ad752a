#include "render/frame_renderer.h"

#include <cstdio>

#include "render/plot.h"

namespace xstiff {

FrameRenderer::FrameRenderer(const mjModel* m, const RenderSettings& settings)
    : context_(m, settings), model_(m), figure_(NewFigure()) {}

mjrRect FrameRenderer::LeftHalf() const {
  const mjrRect full = context_.FullViewport();
  return {0, 0, full.width / 2, full.height};
}

mjrRect FrameRenderer::RightHalf() const {
  const mjrRect full = context_.FullViewport();
  return {full.width / 2, 0, full.width - full.width / 2, full.height};
}

void FrameRenderer::Draw(RenderView& view, double t) {
  if (view.Model() != model_) context_.CheckCompatible(view.Model());
  context_.Bind();
  DrawView(view, t, context_.FullViewport());
}

void FrameRenderer::DrawCompare(RenderView& left, RenderView& right, double t) {
  if (left.Model() != model_) context_.CheckCompatible(left.Model());
  if (right.Model() != model_) context_.CheckCompatible(right.Model());
  context_.Bind();
  const mjrRect a = LeftHalf(), b = RightHalf();
  DrawView(left, t, a);
  DrawView(right, t, b);
  // a thin light divider so the halves read as two panels, not one wide scene
  mjr_rectangle({b.left - 1, 0, 2, b.height}, 0.85f, 0.85f, 0.85f, 1.0f);
}

Image FrameRenderer::Render(RenderView& view, double t) {
  Draw(view, t);
  Image image;
  Read(image);
  return image;
}

Image FrameRenderer::RenderCompare(RenderView& left, RenderView& right, double t) {
  DrawCompare(left, right, t);
  Image image;
  Read(image);
  return image;
}

void FrameRenderer::DrawView(RenderView& view, double t, const mjrRect& viewport) {
  const mjrContext* con = context_.Con();
  const auto& joints = view.Joints();
  const ViewLayout layout = Layout(view, viewport);
  // mjr_render clears only the scene's rectangle and the panels need not tile the rest; the
  // offscreen buffer keeps the previous frame, so clear what neither covers (determinism).
  // Only that: a full-frame rectangle costs as much as a panel on the software rasteriser.
  for (const mjrRect& r : layout.blank) mjr_rectangle(r, 0, 0, 0, 1);
  view.Pose(t);
  mjr_render(layout.scene, &view.Scene(), con);

  // one panel per joint; colours follow the joint's index in the palette
  for (size_t i = 0; i < joints.size(); ++i) {
    FillPhaseFigure(joints[i], view.Traj(), view.Sample(), kPalette[i % kPaletteSize], true, *figure_);
    mjr_figure(layout.panels[i], figure_.get(), con);
  }

  if (view.Options().time_label) {
    // the trajectory's own time, so a frame is labelled with the sample it shows
    char text[160];
    const std::string& label = view.Options().label;
    std::snprintf(text, sizeof(text), "t = %.3f s%s%s", view.Data()->time,
                  label.empty() ? "" : "\n", label.c_str());
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, layout.scene, text, "", con);
  }
}

}  // namespace xstiff
