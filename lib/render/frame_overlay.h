// The 2D layer of a video frame: phase-plot panels and the scene caption (time, variant,
// force scale), painted on the CPU into the read-back frame. It runs in the PNG workers, off
// the render thread (issue 15), and it records every text box it places so a test can check
// that no two labels overlap and none leaves the frame.
//
// Text is sized from the frame height (FrameTextPx), so a 640x480 frame reads like a scaled
// 1280x720 one; tick counts are chosen from the measured label widths, never by a fixed count.
#pragma once

#include <string>
#include <vector>

#include "render/frame_font.h"
#include "render/image.h"
#include "render/phase_panels.h"
#include "render/state_trajectory.h"

namespace xstiff {

// Caption and title text height in pixels for a frame `frame_height` tall; ticks are a bit
// smaller (FrameTickPx). 20 px at 720, 13 px at 480: the size of MuJoCo's mjFONTSCALE_150
// at 720 rows, scaled.
int FrameTextPx(int frame_height);
int FrameTickPx(int frame_height);

// One phase panel: joint `joint`'s orbit over samples [0, upto] of `traj`, in `box`.
struct PanelPaint {
  const PhaseJoint* joint = nullptr;
  const StateTrajectory* traj = nullptr;  // outlives the paint (the view owns it)
  size_t upto = 0;
  PixelBox box;
  Rgb colour;
};

// Lines of text in the top-left corner of `scene` (frame pixels), on a dark backing.
struct CaptionPaint {
  PixelBox scene;
  std::vector<std::string> lines;
};

struct FrameOverlay {
  int frame_height = 0;  // pixels; sets the text size
  std::vector<PanelPaint> panels;
  std::vector<CaptionPaint> captions;
  std::vector<PixelBox> dividers;  // light grey, painted last (between the compare halves)
};

// A text placed in a frame, for the overlap test.
struct PlacedLabel {
  std::string text;
  PixelBox box;
};

// Paints `overlay` into `image` (rows top-down). Appends each text's box to `placed` if
// given. Deterministic: the same overlay and image give the same bytes on any thread.
void PaintOverlay(const FrameOverlay& overlay, Image& image, std::vector<PlacedLabel>* placed = nullptr);

// Tick label of value `v` with `decimals` digits after the point; never "-0".
std::string TickLabel(double v, int decimals);

}  // namespace xstiff
