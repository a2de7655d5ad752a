#include "render/frame_canvas.h"

#include <algorithm>
#include <cmath>

namespace xstiff {

void FillBox(Image& image, const PixelBox& box, Rgb colour) {
  const int x0 = std::max(box.x0, 0), x1 = std::min(box.x1, image.width);
  const int y0 = std::max(box.y0, 0), y1 = std::min(box.y1, image.height);
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* p = &image.rgb[3 * (static_cast<size_t>(y) * image.width + x0)];
    for (int x = x0; x < x1; ++x, p += 3) {
      p[0] = colour.r;
      p[1] = colour.g;
      p[2] = colour.b;
    }
  }
}

Rgb RgbOf(const float rgb[3]) {
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(255 * std::clamp(v, 0.0f, 1.0f))); };
  return {byte(rgb[0]), byte(rgb[1]), byte(rgb[2])};
}

Polyline::Polyline(const PixelBox& clip) : clip_(clip) {}

void Polyline::Draw(Image& image, double width, Rgb colour) {
  const PixelBox clip{std::max(clip_.x0, 0), std::max(clip_.y0, 0), std::min(clip_.x1, image.width),
                      std::min(clip_.y1, image.height)};
  if (clip.Width() <= 0 || clip.Height() <= 0 || xs_.empty()) return;
  coverage_.assign(static_cast<size_t>(clip.Width()) * clip.Height(), 0.0f);
  const double half = 0.5 * width;
  // coverage of a pixel centre at distance d from the segment: 1 inside the half width,
  // falling linearly to 0 over one pixel (a box filter's approximation)
  auto segment = [&](double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    const int x0 = std::max(clip.x0, static_cast<int>(std::floor(std::min(ax, bx) - half - 1)));
    const int x1 = std::min(clip.x1, static_cast<int>(std::ceil(std::max(ax, bx) + half + 1)));
    const int y0 = std::max(clip.y0, static_cast<int>(std::floor(std::min(ay, by) - half - 1)));
    const int y1 = std::min(clip.y1, static_cast<int>(std::ceil(std::max(ay, by) + half + 1)));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const double px = x + 0.5 - ax, py = y + 0.5 - ay;
        const double s = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
        const double d = std::hypot(px - s * dx, py - s * dy);
        const float c = static_cast<float>(std::clamp(half + 0.5 - d, 0.0, 1.0));
        float& cell = coverage_[static_cast<size_t>(y - clip.y0) * clip.Width() + (x - clip.x0)];
        cell = std::max(cell, c);
      }
    }
  };
  if (xs_.size() == 1) segment(xs_[0], ys_[0], xs_[0], ys_[0]);
  for (size_t i = 1; i < xs_.size(); ++i) segment(xs_[i - 1], ys_[i - 1], xs_[i], ys_[i]);

  for (int y = clip.y0; y < clip.y1; ++y) {
    for (int x = clip.x0; x < clip.x1; ++x) {
      const int a = static_cast<int>(std::lround(255 * coverage_[static_cast<size_t>(y - clip.y0) * clip.Width() + (x - clip.x0)]));
      if (a == 0) continue;
      std::uint8_t* p = &image.rgb[3 * (static_cast<size_t>(y) * image.width + x)];
      p[0] = static_cast<std::uint8_t>((colour.r * a + p[0] * (255 - a) + 127) / 255);
      p[1] = static_cast<std::uint8_t>((colour.g * a + p[1] * (255 - a) + 127) / 255);
      p[2] = static_cast<std::uint8_t>((colour.b * a + p[2] * (255 - a) + 127) / 255);
    }
  }
}

}  // namespace xstiff
