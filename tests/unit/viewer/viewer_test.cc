// xstiff view (lib/viewer, docs/viewer.md): the input script's lines are checked with their
// place; the pace names what is slow, drawing or physics (viewer_pace.h); the panels' axes are
// fixed and only widen (panel_axes.h). The session, the window under Xvfb and the CLI:
// tests/e2e/viewer_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/errors.h"
#include "viewer/input_script.h"
#include "viewer/panel_axes.h"
#include "viewer/viewer_pace.h"
#include "viewer/viewer_session.h"

namespace xstiff {
namespace {

TEST(Viewer, ScriptLinesAreCheckedWithTheirPlace) {
  auto error = [](const std::string& text) {
    try {
      ParseInputScript(text, "s.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("# a comment\n0.1 press 10 20\n0.2 move 11 20\n0.3 release\n0.3 key v\n1 screenshot a.png\n2 quit\n"), "");
  EXPECT_EQ(error("0.5 kick 1 2\n"), "s.txt:1:5: script: unknown action 'kick'; expected one of: press, move, release, rpress, "
                                     "rrelease, key, screenshot, quit");
  EXPECT_EQ(error("1 press 10\n"), "s.txt:1:11: script: 'press' takes 2 argument(s): X Y (pixels)");
  EXPECT_EQ(error("1 key w\n"), "s.txt:1:7: script: unknown key 'w'; expected one of: space, s, r, v, h, p, n, q, escape, "
                                "1, 2, 3, 4, 5, 6, 7, 8, 9");
  EXPECT_EQ(error("1 quit\n0.5 quit\n"), "s.txt:2:1: script: times must not decrease");
  EXPECT_EQ(error("x quit\n"), "s.txt:1:1: script: expected a time (s), got 'x'");
}

// A second of 60 Advances of 1/60 s, each stepping `cost` wall seconds per simulated second;
// a frame drawn after every `draw_every`-th, taking `draw` seconds, the others skipped.
ViewerPace Second(double cost, double draw, int draw_every, double dropped = 0) {
  ViewerPace pace;
  for (int i = 0; i < 60; ++i) {
    pace.AddAdvance(1.0 / 60, 1.0 / 60 - dropped / 60, cost * (1.0 / 60 - dropped / 60), dropped / 60);
    if (i % draw_every == 0) {
      pace.AddDraw(draw);
    } else {
      pace.AddSkip();
    }
  }
  return pace;
}

TEST(Viewer, ThePaceNamesWhatIsSlowDrawingOrPhysics) {
  // a quick machine: every frame drawn, physics cheap
  const ViewerPace quick = Second(0.07, 0.010, 1);
  EXPECT_EQ(quick.limit(1), PaceLimit::kNone);
  EXPECT_EQ(PaceText(quick, 1), "x1.00");
  EXPECT_EQ(PaceText(quick, kSlowMotion), "x1.00  (slow motion)");
  EXPECT_NEAR(quick.frames_per_second(), 60, 1e-9);
  // real time kept without skipping, but few frames: the line says what a frame costs
  ViewerPace few;
  for (int i = 0; i < 5; ++i) {
    few.AddAdvance(0.2, 0.2, 0.004, 0);
    few.AddDraw(0.19);
  }
  EXPECT_EQ(few.limit(1), PaceLimit::kNone);
  EXPECT_EQ(PaceText(few, 1), "x1.00  5 fps: drawing 190 ms a frame");

  // slow drawing, frames skipped: physics kept in real time, and the line says it was drawing
  const ViewerPace drawing = Second(0.07, 0.25, 15);
  EXPECT_EQ(drawing.limit(1), PaceLimit::kDrawing);
  EXPECT_FALSE(drawing.dropped());
  EXPECT_NEAR(drawing.real_time_factor(), 1, 1e-12);
  EXPECT_NEAR(drawing.physics_cost(), 0.07, 1e-12);
  EXPECT_NEAR(drawing.draw_seconds(), 0.25, 1e-12);
  EXPECT_EQ(drawing.skipped(), 56);
  EXPECT_EQ(PaceText(drawing, 1), "x1.00  4 fps: drawing 250 ms a frame, frames skipped for the physics");

  // drawing so slow that time was dropped although physics is cheap: behind, because of drawing
  const ViewerPace dropped = Second(0.07, 1.4, 60, 0.3);
  EXPECT_EQ(dropped.limit(1), PaceLimit::kDrawing);
  EXPECT_EQ(PaceText(dropped, 1), "BEHIND x0.70: drawing is slow (1400 ms a frame; physics 0.07 s a simulated s)");

  // stepping alone takes longer than the clock: physics, and no skipping would help
  const ViewerPace physics = Second(1.25, 0.010, 1, 0.2);
  EXPECT_EQ(physics.limit(1), PaceLimit::kPhysics);
  EXPECT_EQ(PaceText(physics, 1), "BEHIND x0.80: physics cannot keep up (1.25 s of stepping a simulated s)");
}

TEST(Viewer, ThePaceLooksBackOneSecond) {
  ViewerPace pace = Second(1.25, 0.01, 1, 0.2);  // a bad second ...
  for (int i = 0; i < 120; ++i) {               // ... then two good ones
    pace.AddAdvance(1.0 / 60, 1.0 / 60, 0.001, 0);
    pace.AddDraw(0.01);
  }
  EXPECT_EQ(pace.limit(1), PaceLimit::kNone);
  EXPECT_FALSE(pace.dropped());
  EXPECT_NEAR(pace.real_time_factor(), 1, 1e-12);
  // the session's whole cost keeps the bad second: 1.25·0.8 + 0.001·2 s of stepping over 2.8 s
  EXPECT_NEAR(pace.physics_cost_total(), (1.25 * 0.8 + 120 * 0.001) / 2.8, 1e-9);
  EXPECT_TRUE(std::isnan(ViewerPace().real_time_factor()));
  EXPECT_EQ(PaceText(ViewerPace(), 1), "x-");
}

TEST(Viewer, PanelAxesAreFixedAndOnlyWidenToTheNext125Value) {
  EXPECT_DOUBLE_EQ(NiceCeiling(0.05), 0.05);
  EXPECT_DOUBLE_EQ(NiceCeiling(0.051), 0.1);
  EXPECT_DOUBLE_EQ(NiceCeiling(0.2), 0.2);
  EXPECT_DOUBLE_EQ(NiceCeiling(0.21), 0.5);
  EXPECT_DOUBLE_EQ(NiceCeiling(3), 5);
  EXPECT_DOUBLE_EQ(NiceCeiling(7), 10);
  PanelAxes axes;
  EXPECT_DOUBLE_EQ(axes.q, kPanelFloorQ);
  EXPECT_DOUBLE_EQ(axes.qd, kPanelFloorQd);
  axes.Cover(0.01, 0.1);  // inside: nothing moves
  EXPECT_DOUBLE_EQ(axes.q, kPanelFloorQ);
  EXPECT_DOUBLE_EQ(axes.qd, kPanelFloorQd);
  axes.Cover(0.07, 0.3);  // past both edges: the next 1-2-5 values
  EXPECT_DOUBLE_EQ(axes.q, 0.1);
  EXPECT_DOUBLE_EQ(axes.qd, 0.5);
  axes.Cover(0.001, 0.001);  // the motion dies down: the axes stay
  EXPECT_DOUBLE_EQ(axes.q, 0.1);
  EXPECT_DOUBLE_EQ(axes.qd, 0.5);
}

}  // namespace
}  // namespace xstiff
