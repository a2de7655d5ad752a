#include "render/picture_overlay.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "common/errors.h"
#include "render/frame_font.h"
#include "render/picture_series.h"

namespace xstiff {

std::string OverlayLabel(double t0, double t1) {
  char text[64];
  std::snprintf(text, sizeof text, "t = %.2f to %.2f s, earlier fainter", t0 == 0 ? 0.0 : t0, t1 == 0 ? 0.0 : t1);
  return text;
}

Image ComposeOverlay(const std::vector<Image>& shots, const std::string& label) {
  XSTIFF_CHECK(!shots.empty());
  const int w = shots[0].width, h = shots[0].height;
  for (const Image& s : shots) XSTIFF_CHECK(s.width == w && s.height == h);
  const int n = static_cast<int>(shots.size());
  const int px = SeriesLabelPx(h);
  const int band = px * 2;  // the label band, as under a strip
  Image overlay(w, h + band);
  std::fill(overlay.rgb.begin(), overlay.rgb.end(), 255);

  // opacity of instant k, of 256
  std::vector<int> opacity(n, 256);
  for (int k = 0; k < n - 1; ++k) opacity[k] = kOverlayFirstOpacity + (256 - kOverlayFirstOpacity) * k / (n - 1);

  std::vector<int> channel(n);
  for (size_t p = 0; p < static_cast<size_t>(w) * h; ++p) {
    // the scene behind: the median of each channel over the shots
    int scene[3];
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < n; ++k) channel[k] = shots[k].rgb[3 * p + c];
      std::nth_element(channel.begin(), channel.begin() + n / 2, channel.end());
      scene[c] = channel[n / 2];
    }
    // the instants in time order, each where it changes the scene; in 1/256 of a level
    int value[3] = {256 * scene[0], 256 * scene[1], 256 * scene[2]};
    for (int k = 0; k < n; ++k) {
      const std::uint8_t* s = &shots[k].rgb[3 * p];
      if (std::abs(s[0] - scene[0]) + std::abs(s[1] - scene[1]) + std::abs(s[2] - scene[2]) <= kOverlayThreshold) continue;
      for (int c = 0; c < 3; ++c) value[c] = (value[c] * (256 - opacity[k]) + 256 * s[c] * opacity[k]) / 256;
    }
    for (int c = 0; c < 3; ++c) overlay.rgb[3 * p + c] = static_cast<std::uint8_t>((value[c] + 128) / 256);
  }

  // the label as large as under a strip, smaller only where it would not fit the width
  FrameFont& font = ThreadFrameFont();
  int text_px = px;
  while (text_px > 8 && font.Measure(label, text_px).Width() > w - 8) --text_px;
  const PixelBox box = font.Measure(label, text_px);
  font.Draw(overlay, label, text_px, (w - box.Width()) / 2, h + (band - box.Height()) / 2, Rgb{0, 0, 0});
  return overlay;
}

}  // namespace xstiff
