// Still figures, axes, the principal plane, frame sequences and the video step.
#include "render/still_figures.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "render/frame_sequence.h"
#include "render/phase_panels.h"
#include "render/plot.h"
#include "render/png_io.h"
#include "render/principal_plane.h"
#include "render_fixture.h"
#include "render/video.h"

namespace xstiff {
namespace {

using RenderFiguresTest = RenderTest;

int CountColour(const Image& image, const float rgb[3]) {
  return CountIn(image, {0, 0, image.width, image.height}, [&](auto c) { return SameColour(c, rgb); });
}

TEST(RenderNiceAxisTest, RoundsOutwardToOneTwoFiveSteps) {
  const Axis a = NiceAxis(-0.83, 0.79, 6);
  EXPECT_DOUBLE_EQ(a.lo, -1.0);
  EXPECT_DOUBLE_EQ(a.hi, 1.0);
  EXPECT_LE(a.ticks, 6);
  EXPECT_EQ(a.decimals, 1);
  const Axis still = NiceAxis(0.3, 0.3);  // a joint at rest still gets a drawable axis
  EXPECT_LT(still.lo, 0.3);
  EXPECT_GT(still.hi, 0.3);
}

TEST(RenderPrincipalPlaneTest, LineAtFortyFiveDegreesIsFoundWithTinySecondVariance) {
  std::vector<double> points;
  for (int k = 0; k < 200; ++k) {
    const double s = 0.01 * (k - 100), wobble = 1e-3 * std::sin(0.7 * k);
    points.insert(points.end(), {0.5 + s / std::sqrt(2.0), wobble, 0.2 + s / std::sqrt(2.0)});
  }
  const PrincipalPlane plane = FitPrincipalPlane(points.data(), points.size() / 3);
  EXPECT_NEAR(plane.axis[0][0], 1 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(plane.axis[0][1], 0, 1e-4);
  EXPECT_NEAR(plane.axis[0][2], 1 / std::sqrt(2.0), 1e-4);
  EXPECT_LT(plane.variance[1] / plane.variance[0], 1e-4);
  EXPECT_NEAR(plane.mean[0], 0.5 - 0.01 / std::sqrt(2.0) / 2, 1e-3);
}

TEST_F(RenderFiguresTest, PhasePortraitTimeSeriesAndPathShowEveryVariant) {
  const StateTrajectory coupled = Swing(1.5);
  StateTrajectory uncoupled = Swing(1.5);  // a smaller orbit of the same model
  for (double& x : uncoupled.qpos) x *= 0.5;
  for (double& x : uncoupled.qvel) x *= 0.5;
  FigureRenderer figures(900, 600);
  const std::vector<NamedTrajectory> both = {{"coupled", &coupled}, {"uncoupled", &uncoupled}};

  const Image portrait = figures.PhasePortrait(model_, both);
  EXPECT_EQ(portrait.width, 900);
  EXPECT_GT(CountColour(portrait, kPalette[0]), 300);
  EXPECT_GT(CountColour(portrait, kPalette[1]), 1500);  // more than its legend entry alone

  const Image path = figures.SitePathFigure(model_, {{"coupled", &coupled}}, "ee");
  EXPECT_GT(CountColour(path, kPalette[0]), 300);
  EXPECT_EQ(CountColour(path, kPalette[1]), 0);

  TimeSeriesPlot velocity{"joint velocity qdot", "rad/s", {}, false, 0, 1};
  for (int j = 0; j < 2; ++j) {
    Curve c{"joint" + std::to_string(j + 1), {}, {}};
    for (size_t k = 0; k < coupled.Size(); ++k) {
      c.t.push_back(coupled.time[k]);
      c.y.push_back(coupled.Qvel(k)[j]);
    }
    velocity.curves.push_back(c);
  }
  Curve q1{"joint1", coupled.time, {}};
  for (size_t k = 0; k < coupled.Size(); ++k) q1.y.push_back(coupled.Qpos(k)[0]);
  TimeSeriesPlot angle{"joint angle q", "rad", {q1}, true, -1, 1};
  const Image series = figures.TimeSeries({velocity, angle});
  EXPECT_GT(CountColour(series, kPalette[0]), 300);
  EXPECT_GT(CountColour(series, kPalette[1]), 300);

  const ScopedFolder scoped("figures");
  const std::string& folder = scoped.Path();
  CheckWritableFolder(folder);
  WritePng(folder + "/phase_portrait.png", portrait, PngOptions::Figures());
  WritePng(folder + "/ee_path.png", path, PngOptions::Figures());
  WritePng(folder + "/time_series.png", series, PngOptions::Figures());
  EXPECT_TRUE(ReadPng(folder + "/phase_portrait.png") == portrait);
  // the frame renderer still works after another context was used
  RenderView view(model_, StillAt(0.5, -0.7), PendulumView());
  EXPECT_GT(CountIn(renderer_->Render(view, 0), renderer_->Full(), [](auto c) { return c[0] > 100; }), 100);
}

TEST_F(RenderFiguresTest, SequenceWritesOneDecodableFramePerFrameTime) {
  const ScopedFolder scoped("sequence");
  const std::string& folder = scoped.Path();
  RenderView view(model_, Swing(0.2), PendulumView());
  SequenceOptions options;
  options.folder = folder;
  options.fps = 30;
  const size_t frames = RenderFrames(*renderer_, view, options);
  EXPECT_EQ(frames, 7u);  // t = 0, 1/30, ..., 6/30 <= 0.2 s
  for (size_t k = 0; k < frames; ++k) {
    const Image image = ReadPng(FramePath(folder, k));
    EXPECT_EQ(image.width, kWidth);
  }
  EXPECT_FALSE(std::filesystem::exists(FramePath(folder, frames)));
  // the last frame is what a direct render at that time gives
  EXPECT_TRUE(ReadPng(FramePath(folder, 6)) == renderer_->Render(view, 6 / 30.0));
}

TEST_F(RenderFiguresTest, SequenceIntoUnwritableFolderFailsBeforeRendering) {
  RenderView view(model_, Swing(0.2), PendulumView());
  SequenceOptions options;
  options.folder = "/proc/xstiff_frames";
  EXPECT_THROW(RenderFrames(*renderer_, view, options), std::runtime_error);
}

TEST_F(RenderFiguresTest, VideoIsMadeOrExplained) {
  const ScopedFolder scoped("video");
  const std::string& folder = scoped.Path();
  RenderView view(model_, Swing(0.2), PendulumView());
  SequenceOptions options;
  options.folder = folder;
  RenderFrames(*renderer_, view, options);
  const VideoResult video = EncodeVideo(folder, options.fps, folder + "/video.mp4");
  if (FindOnPath("ffmpeg").empty()) {
    EXPECT_FALSE(video.made);
    EXPECT_NE(video.note.find("ffmpeg"), std::string::npos);
    EXPECT_NE(video.note.find(folder), std::string::npos);
  } else {
    EXPECT_TRUE(video.made) << video.note;
    EXPECT_GT(std::filesystem::file_size(folder + "/video.mp4"), 1000u);
  }
}

}  // namespace
}  // namespace xstiff

namespace xstiff {
namespace {

TEST(RenderLayoutViewTest, ScenePanelsTileTheViewportWithoutOverlapOrGaps) {
  for (const mjrRect viewport : {mjrRect{0, 0, 1280, 720}, mjrRect{640, 0, 640, 720},
                                 mjrRect{0, 0, 333, 201}}) {
    for (int n = 0; n <= 7; ++n) {
      const ViewLayout layout = LayoutView(viewport, n);
      ASSERT_EQ(static_cast<int>(layout.panels.size()), n);
      std::vector<mjrRect> all = layout.panels;
      all.push_back(layout.scene);
      // every pixel of the viewport in exactly one rectangle
      std::vector<int> cover(viewport.width * viewport.height, 0);
      for (const mjrRect& r : all) {
        for (int y = r.bottom; y < r.bottom + r.height; ++y) {
          for (int x = r.left; x < r.left + r.width; ++x) {
            ASSERT_TRUE(x >= viewport.left && x < viewport.left + viewport.width && y >= 0 &&
                        y < viewport.height) << "n=" << n;
            ++cover[(y - viewport.bottom) * viewport.width + (x - viewport.left)];
          }
        }
      }
      EXPECT_EQ(std::count(cover.begin(), cover.end(), 1), static_cast<long>(cover.size()))
          << "viewport " << viewport.width << "x" << viewport.height << ", n=" << n;
    }
  }
}

}  // namespace
}  // namespace xstiff
