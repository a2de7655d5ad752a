#include "render/picture_series.h"

#include <algorithm>
#include <cstdio>

#include "common/errors.h"
#include "render/frame_font.h"
#include "render/frame_overlay.h"
#include "render/frame_renderer.h"

namespace xstiff {

std::vector<double> SeriesTimes(double t0, double t1, int n) {
  XSTIFF_CHECK(n >= 1);
  std::vector<double> times;
  // by index, not by accumulation: the last instant is t1 exactly
  for (int k = 0; k < n; ++k) times.push_back(n == 1 ? t0 : t0 + (t1 - t0) * k / (n - 1));
  return times;
}

std::string SeriesLabel(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "t = %.2f s", t == 0 ? 0.0 : t);  // never "-0.00"
  return text;
}

int SeriesLabelPx(int shot_height) { return FrameTextPx(shot_height) * 3 / 2; }

Image ComposeStrip(const std::vector<Image>& shots, const std::vector<std::string>& labels) {
  XSTIFF_CHECK(!shots.empty() && labels.size() == shots.size());
  const int w = shots[0].width, h = shots[0].height;
  for (const Image& s : shots) XSTIFF_CHECK(s.width == w && s.height == h);
  const int n = static_cast<int>(shots.size());
  const int px = SeriesLabelPx(h);
  const int band = px * 2;  // the label band: a line and its margins
  Image strip(n * w + (n - 1) * kSeriesGap, h + band);
  std::fill(strip.rgb.begin(), strip.rgb.end(), 255);
  FrameFont& font = ThreadFrameFont();
  for (int k = 0; k < n; ++k) {
    const int x0 = k * (w + kSeriesGap);
    for (int y = 0; y < h; ++y) {
      std::copy_n(&shots[k].rgb[3 * static_cast<size_t>(y) * w], 3 * static_cast<size_t>(w),
                  &strip.rgb[3 * (static_cast<size_t>(y) * strip.width + x0)]);
    }
    const PixelBox box = font.Measure(labels[k], px);
    font.Draw(strip, labels[k], px, x0 + (w - box.Width()) / 2, h + (band - box.Height()) / 2, Rgb{0, 0, 0});
  }
  return strip;
}

std::vector<Image> SnapshotSeries(const mjModel* m, const StateTrajectory& traj, ViewOptions options,
                                  const std::vector<double>& times) {
  options.phase_panels = false;
  options.time_label = false;
  options.label.clear();
  RenderSettings settings;
  settings.width = kSeriesShotWidth;
  settings.height = kSeriesShotHeight;
  settings.samples = 4;  // a figure, not a video frame: smooth edges are worth the time here
  FrameRenderer renderer(m, settings);
  RenderView view(m, traj, options);
  std::vector<Image> shots;
  for (double t : times) {
    renderer.Draw(view, t);
    Image image;
    renderer.Read(image);
    if (IsUniform(image)) {
      throw RunError("a picture-series snapshot came out a single flat colour: the GL context (" +
                     renderer.Context().Gl().Description() + ") does not draw. Try the other backend with XSTIFF_GL.");
    }
    shots.push_back(std::move(image));
  }
  return shots;
}

Image PictureSeries(const mjModel* m, const StateTrajectory& traj, const ViewOptions& options,
                    const std::vector<double>& times) {
  std::vector<std::string> labels;
  for (double t : times) labels.push_back(SeriesLabel(t));
  return ComposeStrip(SnapshotSeries(m, traj, options, times), labels);
}

}  // namespace xstiff
