// Drawing primitives for the 2D layer of video frames, on the CPU into an Image (rows
// top-down): filled boxes and anti-aliased polylines. Pure integer/double arithmetic in a
// fixed order, so the same call gives the same bytes on any thread.
#pragma once

#include <vector>

#include "render/frame_font.h"
#include "render/image.h"

namespace xstiff {

void FillBox(Image& image, const PixelBox& box, Rgb colour);

// A polyline through (x[i], y[i]) (pixels, y down), `width` pixels wide, anti-aliased and
// clipped to `clip`. Coverage is the maximum over segments (not a sum), so the joints of a
// dense curve are not darker than its segments.
class Polyline {
 public:
  explicit Polyline(const PixelBox& clip);
  void Add(double x, double y) {
    xs_.push_back(x);
    ys_.push_back(y);
  }
  void Draw(Image& image, double width, Rgb colour);

 private:
  PixelBox clip_;
  std::vector<double> xs_, ys_;
  std::vector<float> coverage_;  // (clip height x clip width)
};

Rgb RgbOf(const float rgb[3]);

}  // namespace xstiff
