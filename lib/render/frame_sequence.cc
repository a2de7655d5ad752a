#include "render/frame_sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/cancellation.h"
#include "common/errors.h"
#include "render/png_queue.h"
#include "render/visibility.h"

namespace xstiff {
namespace {

// A view drawn into a part of the frame, as the blank-frame checks need it.
struct DrawnView {
  const RenderView* view;
  mjrRect viewport;  // its part of the frame, panels included
  const char* name;  // "" for a single view, "left" or "right" in the compare layout
};

// Why the first frame shows nothing, when it does not: the model's geoms hidden or transparent
// (checked on every first frame: a floor can fill the picture while the robot is invisible),
// and, for a frame of one flat colour, a camera that sees no geom; "" if none of these.
std::string BlankCause(const std::vector<DrawnView>& views, int frame_height, bool uniform) {
  for (const DrawnView& v : views) {
    std::string why = NothingToDraw(v.view->Model(), v.view->Opt(), v.view->Scene());
    if (why.empty() && uniform) {
      why = NothingInView(v.view->Scene(), FrameRenderer::Layout(*v.view, v.viewport).scene, frame_height);
    }
    if (!why.empty()) return *v.name ? std::string(v.name) + " view: " + why : why;
  }
  return "";
}

// Draws frames at t0, t0 + 1/fps, ... up to t1 with `draw`, reading each into a recycled
// buffer and queueing it for encoding.
size_t RunFrames(FrameRenderer& renderer, double t0, double t1, const SequenceOptions& options,
                 const std::vector<DrawnView>& views, const std::function<void(double)>& draw) {
  if (!(options.fps > 0)) throw InputError("frame rate must be positive (fps)");
  if (options.folder.empty()) throw InputError("no folder given for the frames");
  // a NaN end time would make the frame count below undefined (and huge)
  if (!std::isfinite(t0) || !std::isfinite(t1) || t1 < t0) {
    throw RunError("cannot draw frames: the trajectory's times are not finite or go backwards");
  }
  CheckWritableFolder(options.folder);

  PngWriteQueue queue(options.png, options.png_workers, options.queue_capacity);
  // frame times by index, not by accumulation, so the count does not drift with rounding
  const size_t frames = static_cast<size_t>(std::floor((t1 - t0) * options.fps + 1e-9)) + 1;
  for (size_t k = 0; k < frames; ++k) {
    ThrowIfInterrupted(" while drawing frames; the frames folder is incomplete");
    draw(t0 + k / options.fps);
    Image image = queue.TakeBuffer();
    renderer.ReadBottomUp(image);
    if (k == 0) {
      // the model's own reasons first: only a scene with something in view that still comes out
      // one flat colour (the floor, the sky, the robot all missing) is a context that does not draw
      const bool uniform = IsUniform(image);
      const std::string why = BlankCause(views, renderer.Context().Settings().height, uniform);
      if (!why.empty()) throw InputError("cannot draw frames of the model: " + why);
      if (uniform) {
        throw RunError("the first frame is a single flat colour although the model has geoms in view: the GL context (" +
                       renderer.Context().Gl().Description() + ") does not draw. Try the other backend with XSTIFF_GL.");
      }
    }
    QueueFrame(renderer, queue, FramePath(options.folder, k), std::move(image));
    if (options.progress) options.progress(k + 1, frames);
  }
  queue.Finish();
  return frames;
}

}  // namespace

void QueueFrame(const FrameRenderer& renderer, PngWriteQueue& queue, std::string path, Image bottom_up) {
  // the overlay points into the views (trajectories, joints), which outlive queue.Finish()
  queue.Push(std::move(path), std::move(bottom_up), [overlay = renderer.Overlay()](Image& image) {
    FinishFrame(overlay, image);
  });
}

std::string FramePath(const std::string& folder, size_t k) {
  char name[32];
  std::snprintf(name, sizeof(name), kFramePattern, static_cast<int>(k));
  return folder + "/" + name;
}

size_t RenderFrames(FrameRenderer& renderer, RenderView& view, const SequenceOptions& options) {
  return RunFrames(renderer, view.StartTime(), view.EndTime(), options, {{&view, renderer.Full(), ""}},
                   [&](double t) { renderer.Draw(view, t); });
}

size_t RenderCompareFrames(FrameRenderer& renderer, RenderView& left, RenderView& right,
                           const SequenceOptions& options) {
  const double t0 = std::min(left.StartTime(), right.StartTime());
  const double t1 = std::max(left.EndTime(), right.EndTime());
  return RunFrames(renderer, t0, t1, options,
                   {{&left, renderer.LeftHalf(), "left"}, {&right, renderer.RightHalf(), "right"}},
                   [&](double t) { renderer.DrawCompare(left, right, t); });
}

}  // namespace xstiff
