// A run's three pictures (figures/run_pictures.h) written to a folder and read back, frame
// sequences and the video step. Axes and the layout: tests/unit/render/render_figures_test.cc;
// the pictures' text: tests/unit/figures/paper_figures_test.cc.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "figures/paper_figures.h"
#include "figures/run_pictures.h"
#include "plot/paper_layout.h"
#include "plot/paper_plot.h"
#include "render/frame_sequence.h"
#include "render/png_io.h"
#include "render/video.h"
#include "render_fixture.h"
#include "scenario/scenario.h"

namespace xstiff {
namespace {

using RenderFiguresTest = RenderTest;

constexpr int kManyJoints = 10;  // more than the 8 curves a panel of the old figures held

// A run of kManyJoints joints: each swings at its own frequency, the end effector goes round a
// tilted circle of radius 0.1 m, the energies exchange; a throw's controls u and a virtual
// run's joint energies too, so every panel of the time series is there.
Recording ManyJointRun() {
  std::vector<std::string> columns = {"time", "ee:x", "ee:y", "ee:z", "E:kin", "E:spring", "E:gravity", "E:total"};
  for (const char* prefix : {"q:", "qd:", "E_joint:", "u:"}) {
    for (int j = 1; j <= kManyJoints; ++j) columns.push_back(prefix + std::string("joint") + std::to_string(j));
  }
  Recording rec(columns);
  std::vector<double> row(columns.size());
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.001 * k, a = 2 * M_PI * t;
    row = {t, 0.5 + 0.1 * std::cos(a), 0.1 * std::sin(a) * std::cos(0.3), 1 + 0.1 * std::sin(a) * std::sin(0.3),
           1 - std::cos(2 * a), 1 + std::cos(2 * a), 80 + 0.1 * t, 82 + 0.01 * t};
    for (int j = 1; j <= kManyJoints; ++j) row.push_back(0.1 * j * std::sin(j * a));
    for (int j = 1; j <= kManyJoints; ++j) row.push_back(0.1 * j * j * 2 * M_PI * std::cos(j * a));
    for (int j = 1; j <= kManyJoints; ++j) row.push_back(0.5 + 0.5 * std::sin(j * a));
    for (int j = 1; j <= kManyJoints; ++j) row.push_back(std::cos(j * a));
    rec.Append(row.data());
  }
  return rec;
}

// The first variant of fig02 (coupled, K(q) = 50·M(q)), its joints left to the recording.
Scenario CoupledRun() {
  Scenario s = LoadScenarioFile(test::SourcePath("scenarios/fig02_free_oscillation.yaml")).variants.front();
  s.joints.clear();
  return s;
}

TEST(RenderFigures, RunPicturesShowEveryJointAndACurvePerColumn) {
  const Recording rec = ManyJointRun();
  const Scenario s = CoupledRun();
  const std::vector<double> q3 = RecordedColumn(&rec, "q:joint3");

  // a panel per joint, its own q against q̇, in the coupled colour
  const PaperFigure portrait = RunPhasePortrait(rec, s, {});
  ASSERT_EQ(portrait.panels.size(), static_cast<size_t>(kManyJoints));
  EXPECT_EQ(portrait.panels[2].title, "joint 3");
  ASSERT_EQ(portrait.panels[2].series.size(), 1u);
  EXPECT_EQ(portrait.panels[2].series[0].x, q3);
  EXPECT_EQ(portrait.panels[2].series[0].style, kCoupledStyle);
  EXPECT_EQ(portrait.panels[2].x_label, "q (rad)");
  EXPECT_EQ(RunPhasePortrait(rec, s, {"joint3"}).panels[2].x_label, "q (m)");  // a slide joint

  // one panel a quantity however many curves: velocities, energies, joint energies, controls
  const PaperFigure series = RunTimeSeries(rec, s, {});
  ASSERT_EQ(series.panels.size(), 4u);
  const PaperPanel& velocity = series.panels[0];
  ASSERT_EQ(velocity.series.size(), static_cast<size_t>(kManyJoints));
  std::set<std::pair<int, int>> looks;
  for (const PaperSeries& c : velocity.series) looks.insert({c.style, c.dash});
  EXPECT_EQ(looks.size(), velocity.series.size()) << "two joints look alike";
  EXPECT_EQ(series.panels[1].series.size(), 4u);  // kinetic, spring, gravity, total
  EXPECT_EQ(series.panels[1].series[2].y.front(), 0.0) << "gravity drawn as its change from t = 0";
  EXPECT_EQ(series.panels[2].series.size(), static_cast<size_t>(kManyJoints));
  const PaperPanel& control = series.panels[3];
  ASSERT_EQ(control.series.size(), static_cast<size_t>(kManyJoints));
  for (int j = 0; j < kManyJoints; ++j) {  // a joint's control in its velocity's look
    EXPECT_EQ(control.series[j].label, velocity.series[j].label);
    EXPECT_EQ(control.series[j].style, velocity.series[j].style);
    EXPECT_EQ(control.series[j].dash, velocity.series[j].dash);
  }

  // stacked on one time axis: an instant at one x in every panel, though the panels' y
  // labels differ in width (q̇ to ±60 rad/s, energies 0-2 J)
  const FigurePlacement stacked = PlaceFigure(series);
  for (const PanelPlacement& pane : stacked.panels) {
    EXPECT_DOUBLE_EQ(pane.x0, stacked.panels[0].x0);
    EXPECT_DOUBLE_EQ(pane.x1, stacked.panels[0].x1);
  }

  // the circle in its own plane: var₂/var₁ = 1, and equal scales on the page
  const PaperFigure path = RunEePath(rec, s);
  ASSERT_EQ(path.panels.size(), 1u);
  EXPECT_NE(path.panels[0].series[0].label.find("var₂/var₁ = 1"), std::string::npos) << path.panels[0].series[0].label;
  const FigurePlacement place = PlaceFigure(path);
  const PanelPlacement& pane = place.panels[0];
  const double pt_per_m_x = (pane.x1 - pane.x0) * place.width_pt / (pane.x.hi - pane.x.lo);
  const double pt_per_m_y = (pane.y1 - pane.y0) * place.height_pt / (pane.y.hi - pane.y.lo);
  EXPECT_NEAR(pt_per_m_x / pt_per_m_y, 1.0, 1e-9);

  // drawn as the run draws them, read back
  const ScopedFolder scoped("figures");
  const std::string& folder = scoped.Path();
  CheckWritableFolder(folder);
  for (const auto& [name, fig] : {std::pair{"phase_portrait.png", &portrait}, std::pair{"ee_path.png", &path},
                                  std::pair{"timeseries.png", &series}}) {
    const PaperLayout layout = WritePaperFigure(folder + "/" + name, *fig, FigureFormat::kPng);
    for (const std::string& problem : LayoutProblems(layout)) ADD_FAILURE() << name << ": " << problem;
    const Image image = ReadPng(folder + "/" + name);
    EXPECT_EQ(image.width, std::lround(2 * kTextWidthPt)) << name;  // 2 pixels a point (plot/paper_plot.cc)
    EXPECT_FALSE(IsUniform(image)) << name;
  }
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
