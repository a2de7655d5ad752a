// Shared setup of the render tests: the double pendulum, one frame renderer per suite (a
// GL context per test would cost seconds for nothing), and pixel-colour helpers.
// Frames are 960x540: wider than the model's 640x480 offscreen buffer (that path is tested)
// and about half the pixels of 1280x720, so the suite stays fast on the software renderer.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/errors.h"
#include "model/model.h"
#include "render/frame_renderer.h"
#include "render/image.h"
#include "output/run_renders.h"
#include "render/state_trajectory.h"
#include "test_support.h"

namespace xstiff {

// Link and site colours of models/double_pendulum.xml.
constexpr float kLink1Rgb[3] = {0.85f, 0.45f, 0.10f};
constexpr float kLink2Rgb[3] = {0.10f, 0.45f, 0.85f};
constexpr float kSiteRgb[3] = {0.90f, 0.10f, 0.10f};

// Hue in degrees 0..360 and saturation 0..1 of an RGB colour (channels 0..1).
inline void HueSaturation(double r, double g, double b, double* hue, double* saturation) {
  const double hi = std::max(r, std::max(g, b)), lo = std::min(r, std::min(g, b));
  const double chroma = hi - lo;
  *saturation = hi > 0 ? chroma / hi : 0;
  double h = 0;
  if (chroma > 0) {
    if (hi == r) h = std::fmod((g - b) / chroma, 6.0);
    else if (hi == g) h = (b - r) / chroma + 2;
    else h = (r - g) / chroma + 4;
  }
  *hue = h < 0 ? 60 * h + 360 : 60 * h;
}

// Same colour as `rgb` as far as lighting allows: diffuse light scales the channels and a
// specular highlight mixes in white, both keep the hue. So compare hue, and require the
// pixel to be lit and saturated enough to have one. The scene's colours are far apart in
// hue: site red 0 deg, link1 orange 28 deg, trace green ~140 deg, link2 blue 212 deg;
// background black and the base grey have no hue.
inline bool SameHue(const std::array<std::uint8_t, 3>& pixel, const float rgb[3],
                    double tolerance_deg = 10) {
  double hue, sat, ref_hue, ref_sat;
  HueSaturation(pixel[0] / 255.0, pixel[1] / 255.0, pixel[2] / 255.0, &hue, &sat);
  HueSaturation(rgb[0], rgb[1], rgb[2], &ref_hue, &ref_sat);
  const int brightest = std::max<int>(pixel[0], std::max<int>(pixel[1], pixel[2]));
  if (brightest < 40 || sat < 0.35) return false;
  const double diff = std::fabs(hue - ref_hue);
  return std::min(diff, 360 - diff) < tolerance_deg;
}

// Exact colour as drawn by mjr_figure (no lighting), within a small tolerance per channel.
inline bool SameColour(const std::array<std::uint8_t, 3>& pixel, const float rgb[3],
                       int tolerance = 12) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(pixel[i] - static_cast<int>(std::lround(255 * rgb[i]))) > tolerance) return false;
  }
  return true;
}

// Pixels of `image` inside GL rect `r` (bottom-left origin) matching `pred`.
template <typename Pred>
int CountIn(const Image& image, const mjrRect& r, Pred pred) {
  int count = 0;
  for (int y = image.height - r.bottom - r.height; y < image.height - r.bottom; ++y) {
    for (int x = r.left; x < r.left + r.width; ++x) count += pred(image.At(x, y)) ? 1 : 0;
  }
  return count;
}

// A fresh folder under the test temp dir, removed with everything in it at scope exit.
class ScopedFolder {
 public:
  explicit ScopedFolder(const std::string& name)
      : path_(::testing::TempDir() + "/xstiff_render_" + name + "_" + std::to_string(getpid())) {
    std::filesystem::remove_all(path_);
  }
  ~ScopedFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::string& Path() const { return path_; }

 private:
  std::string path_;
};

class RenderTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 960;   // pixels
  static constexpr int kHeight = 540;  // pixels

  static RenderSettings FrameSettings() {
    RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    return settings;
  }

  // a MuJoCo warning fails the test, as everywhere (test_main.cc); one raised while the suite
  // sets up is charged to its first test
  static void SetUpTestSuite() {
    if (!model_) model_ = LoadModel(test::SourcePath("models/double_pendulum.xml")).release();
    if (!renderer_) renderer_ = std::make_unique<FrameRenderer>(model_, FrameSettings());
  }

  static void TearDownTestSuite() {
    // every renderer of this thread goes now, inside main: see gl_context.h on lifetimes
    renderer_.reset();
    ReleaseThreadRenderers();
  }

  // A still trajectory at configuration q (rad), q̇ as given, `n` samples 1 ms apart.
  static StateTrajectory StillAt(double q1, double q2, int n = 1);
  // A swinging motion over `seconds`, orbits of visible size in the phase plane.
  static StateTrajectory Swing(double seconds);
  // The camera looking at the pendulum's plane along +y.
  static ViewOptions PendulumView();

  static inline mjModel* model_ = nullptr;  // kept for the process: models own no GL state
  static inline std::unique_ptr<FrameRenderer> renderer_;
};

inline StateTrajectory RenderTest::StillAt(double q1, double q2, int n) {
  StateTrajectory traj;
  traj.nq = model_->nq;
  traj.nv = model_->nv;
  const double q[2] = {q1, q2}, qdot[2] = {0, 0};
  for (int k = 0; k < n; ++k) traj.Append(0.001 * k, q, qdot);
  return traj;
}

inline StateTrajectory RenderTest::Swing(double seconds) {
  StateTrajectory traj;
  traj.nq = model_->nq;
  traj.nv = model_->nv;
  for (int k = 0; k * 0.001 <= seconds + 1e-9; ++k) {
    const double t = 0.001 * k;
    const double q[2] = {0.8 * std::sin(7 * t), 0.6 * std::sin(9 * t + 0.5)};
    const double qdot[2] = {5.6 * std::cos(7 * t), 5.4 * std::cos(9 * t + 0.5)};
    traj.Append(t, q, qdot);
  }
  return traj;
}

inline ViewOptions RenderTest::PendulumView() {
  ViewOptions options;
  FreeCamera cam;
  cam.lookat[2] = -0.35;
  cam.distance = 1.6;
  cam.azimuth = 90;
  cam.elevation = -5;
  options.camera = cam;
  options.trace_site = "ee";
  return options;
}

}  // namespace xstiff
