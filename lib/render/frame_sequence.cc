#include "render/frame_sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <utility>

#include "common/cancellation.h"
#include "common/errors.h"
#include "render/png_queue.h"

namespace xstiff {
namespace {

// Draws frames at t0, t0 + 1/fps, ... up to t1 with `draw`, reading each into a recycled
// buffer and queueing it for encoding.
size_t RunFrames(FrameRenderer& renderer, double t0, double t1, const SequenceOptions& options,
                 const std::function<void(double)>& draw) {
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
    // the scene alone is never one flat colour (the floor, the sky, the robot); a broken context's is
    if (k == 0 && IsUniform(image)) {
      throw RunError("the first frame is a single flat colour: the GL context (" +
                               renderer.Context().Gl().Description() +
                               ") does not draw. Try the other backend with XSTIFF_GL.");
    }
    QueueFrame(renderer, queue, FramePath(options.folder, k), std::move(image));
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
  return RunFrames(renderer, view.StartTime(), view.EndTime(), options,
                   [&](double t) { renderer.Draw(view, t); });
}

size_t RenderCompareFrames(FrameRenderer& renderer, RenderView& left, RenderView& right,
                           const SequenceOptions& options) {
  const double t0 = std::min(left.StartTime(), right.StartTime());
  const double t1 = std::max(left.EndTime(), right.EndTime());
  return RunFrames(renderer, t0, t1, options,
                   [&](double t) { renderer.DrawCompare(left, right, t); });
}

}  // namespace xstiff
