#include "render/frame_renderer.h"

#include <cstdio>

#include "render/frame_canvas.h"
#include "render/mjv_figure.h"

namespace xstiff {
namespace {

// A GL rectangle (rows from the bottom) as a box of an image `height` rows tall (rows from the top).
PixelBox BoxOf(const mjrRect& r, int height) {
  return {r.left, height - (r.bottom + r.height), r.left + r.width, height - r.bottom};
}

}  // namespace

FrameRenderer::FrameRenderer(const mjModel* m, const RenderSettings& settings)
    : context_(m, settings), model_(m) {}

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
  overlay_ = FrameOverlay{};
  overlay_.frame_height = context_.Settings().height;
  DrawView(view, t, context_.FullViewport());
}

void FrameRenderer::DrawCompare(RenderView& left, RenderView& right, double t) {
  if (left.Model() != model_) context_.CheckCompatible(left.Model());
  if (right.Model() != model_) context_.CheckCompatible(right.Model());
  context_.Bind();
  overlay_ = FrameOverlay{};
  overlay_.frame_height = context_.Settings().height;
  const mjrRect a = LeftHalf(), b = RightHalf();
  DrawView(left, t, a);
  DrawView(right, t, b);
  // a thin light divider so the halves read as two panels, not one wide scene
  overlay_.dividers.push_back(BoxOf({b.left - 1, 0, 2, b.height}, context_.Settings().height));
}

void FrameRenderer::Read(Image& image) {
  ReadBottomUp(image);
  FinishFrame(overlay_, image);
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
  const auto& joints = view.Joints();
  const ViewLayout layout = Layout(view, viewport);
  // only the scene is drawn by GL; the panels' rectangles are painted over entirely on the
  // CPU, so nothing of an earlier frame shows through there (determinism)
  view.Pose(t);
  mjr_render(layout.scene, &view.Scene(), context_.Con());

  const int height = context_.Settings().height;
  // one panel per joint; colours follow the joint's index in the palette
  for (size_t i = 0; i < joints.size(); ++i) {
    overlay_.panels.push_back(
        {&joints[i], &view.Traj(), view.Sample(), BoxOf(layout.panels[i], height), RgbOf(kPalette[i % kPaletteSize])});
  }
  if (view.Options().time_label) {
    // the trajectory's own time, so a frame is labelled with the sample it shows
    char time[64];
    std::snprintf(time, sizeof(time), "t = %.3f s", view.Data()->time);
    CaptionPaint caption{BoxOf(layout.scene, height), {time}};
    if (!view.Options().label.empty()) caption.lines.push_back(view.Options().label);
    if (view.ForceScale() > 0) {
      // the arrow's length is s·|f|: its scale in words, so a reader can measure it
      char force[96];
      std::snprintf(force, sizeof(force), "force %.1f N, arrow %g cm per N", mju_norm3(view.Force()),
                    100 * view.ForceScale());
      caption.lines.push_back(force);
    }
    overlay_.captions.push_back(std::move(caption));
  }
}

void FinishFrame(const FrameOverlay& overlay, Image& image) {
  FlipRows(image);
  PaintOverlay(overlay, image);
}

}  // namespace xstiff
