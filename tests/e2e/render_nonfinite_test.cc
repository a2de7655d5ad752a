// Figures from recordings with NaN and Inf rows (a run that diverged keeps its rows up to the
// divergence): every figure draws, leaves the non-finite points out and still shows the rest
// (axes alone: tests/unit/render/render_nonfinite_test.cc).
// A NaN once made SitePathFigure loop forever; each case runs in a forked child with an alarm,
// so a regression fails with "killed by signal 14" instead of hanging the suite.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/model.h"
#include "render/mjv_figure.h"
#include "render/still_figures.h"
#include "test_support.h"

namespace xstiff {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Codes the child returns; 0 = drawn as expected.
enum : int { kDrawn = 0, kWrongSize = 1, kNoCurve = 2 };

// A swing of the double pendulum, 1000 samples; rows from `bad_from` on hold `bad`.
StateTrajectory SwingWithBadTail(const mjModel* m, size_t bad_from, double bad) {
  StateTrajectory traj;
  traj.nq = m->nq;
  traj.nv = m->nv;
  for (size_t k = 0; k < 1000; ++k) {
    const double t = 0.001 * k;
    double q[2] = {0.8 * std::sin(7 * t), 0.6 * std::sin(9 * t + 0.5)};
    double qdot[2] = {5.6 * std::cos(7 * t), 5.4 * std::cos(9 * t + 0.5)};
    if (k >= bad_from) q[0] = q[1] = qdot[0] = qdot[1] = bad;
    traj.Append(t, q, qdot);
  }
  return traj;
}

// Pixels in the first curve colour: the curve was drawn.
int CurvePixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.At(x, y);
      bool same = true;
      for (int i = 0; i < 3; ++i) same &= std::abs(p[i] - static_cast<int>(std::lround(255 * kPalette[0][i]))) <= 12;
      n += same;
    }
  }
  return n;
}

// With no drawable point the figure must still finish; its legend shows the colour anyway.
int Verdict(const Image& image, bool expect_curve) {
  if (image.width != 400 || image.height != 300) return kWrongSize;
  if (expect_curve && CurvePixels(image) < 50) return kNoCurve;
  return kDrawn;
}

// Draws `figure` (given the model and the trajectory) in a child, for each bad tail.
void ExpectDrawsWithBadRows(const std::function<Image(FigureRenderer&, const mjModel*, const StateTrajectory&)>& figure) {
  struct Case {
    const char* what;
    size_t bad_from;
    double bad;
    bool curve;
  };
  for (const Case& c : {Case{"NaN tail", 600, kNaN, true}, Case{"Inf tail", 600, kInf, true},
                        Case{"huge tail", 600, 1e300, true}, Case{"NaN from the start", 0, kNaN, false},
                        Case{"-Inf from the second row", 1, -kInf, false}}) {
    const int code = test::RunInChild([&] {
      const ModelPtr m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
      const StateTrajectory traj = SwingWithBadTail(m.get(), c.bad_from, c.bad);
      FigureRenderer figures(400, 300);
      return Verdict(figure(figures, m.get(), traj), c.curve);
    });
    EXPECT_EQ(code, kDrawn) << c.what << " (142 = killed by the alarm: the figure did not finish)";
  }
}

TEST(RenderNonFinite, SitePathFigureDrawsAroundNaNAndInfRows) {
  ExpectDrawsWithBadRows([](FigureRenderer& f, const mjModel* m, const StateTrajectory& traj) {
    return f.SitePathFigure(m, {{"diverged", &traj}}, "ee");
  });
}

TEST(RenderNonFinite, PhasePortraitDrawsAroundNaNAndInfRows) {
  ExpectDrawsWithBadRows([](FigureRenderer& f, const mjModel* m, const StateTrajectory& traj) {
    return f.PhasePortrait(m, {{"diverged", &traj}});
  });
}

TEST(RenderNonFinite, TimeSeriesAndLinePlotDrawAroundNaNAndInfValues) {
  ExpectDrawsWithBadRows([](FigureRenderer& f, const mjModel*, const StateTrajectory& traj) {
    Curve curve{"q1", traj.time, {}};
    for (size_t k = 0; k < traj.Size(); ++k) curve.y.push_back(traj.Qpos(k)[0]);
    return f.TimeSeries({TimeSeriesPlot{"joint angle", "rad", {curve}}});
  });
  ExpectDrawsWithBadRows([](FigureRenderer& f, const mjModel*, const StateTrajectory& traj) {
    XYLine line{"q1 vs q2", {}, {}};
    for (size_t k = 0; k < traj.Size(); ++k) {
      line.x.push_back(traj.Qpos(k)[0]);
      line.y.push_back(traj.Qpos(k)[1]);
    }
    return f.LinePlot("path", "q1", {line});
  });
}

}  // namespace
}  // namespace xstiff
