// Still figures, frame sequences and the video step, written to a folder and read back. Axes,
// the principal plane and the layout: tests/unit/render/render_figures_test.cc.
#include "render/still_figures.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "render/frame_sequence.h"
#include "render/phase_panels.h"
#include "render/mjv_figure.h"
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
