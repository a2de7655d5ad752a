// A run's frames: FOLDER/frame_00000.png ... at a fixed rate of simulated time.
//
// Rendering happens only at frame times (the trajectory is already recorded, so stepping is
// never slowed). The render thread draws the 3D scene and reads it back; a PngWriteQueue's
// worker flips the rows, paints the panels and caption and runs zlib, in parallel with the
// next frame's rendering.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "render/frame_renderer.h"
#include "render/png_io.h"
#include "render/png_queue.h"
#include "render/render_view.h"

namespace xstiff {

struct SequenceOptions {
  std::string folder;      // created if missing; must be writable
  double fps = 30;         // frames per second of simulated time
  PngOptions png = PngOptions::Frames();
  int png_workers = 1;     // one: the other core is busy rasterising (llvmpipe threads)
  size_t queue_capacity = 4;  // frames in flight, 2.7 MB each at 1280x720
  // after each frame drawn: (frames done, frames in all); empty = none (the frames are the same)
  std::function<void(size_t, size_t)> progress;
};

// Queues the frame `renderer` drew last, read back bottom-up into `bottom_up`, to be finished
// (FinishFrame) and written to `path` by a worker of `queue`. The views drawn must outlive
// queue.Finish().
void QueueFrame(const FrameRenderer& renderer, PngWriteQueue& queue, std::string path, Image bottom_up);

// FOLDER/frame_%05d.png for index `k`; the pattern ffmpeg is given.
std::string FramePath(const std::string& folder, size_t k);
constexpr const char* kFramePattern = "frame_%05d.png";

// Renders `view` from its first to its last sample time. Returns the number of frames.
// Throws std::runtime_error for an unwritable folder before rendering anything.
size_t RenderFrames(FrameRenderer& renderer, RenderView& view, const SequenceOptions& options);

// Side by side over the union of both views' time spans; the shorter one holds its last pose.
size_t RenderCompareFrames(FrameRenderer& renderer, RenderView& left, RenderView& right,
                           const SequenceOptions& options);

}  // namespace xstiff
