// A run's pictures (figures/run_pictures.h) from recordings with NaN, Inf and huge rows (a run
// that diverged keeps its rows up to the divergence): every picture is written, leaves those
// points out of its curves and ranges and still shows the rest (axes alone:
// tests/unit/render/render_nonfinite_test.cc).
// A NaN once made the end-effector path loop forever; each case runs in a forked child with an
// alarm, so a regression fails with "killed by signal 14" instead of hanging the suite.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "figures/run_pictures.h"
#include "plot/paper_layout.h"
#include "plot/paper_plot.h"
#include "render/png_io.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Codes the child returns; 0 = drawn as expected.
enum : int { kDrawn = 0, kBadValueKept = 1, kNoCurve = 2, kRangeBlownUp = 3, kNoPicture = 4 };

// A swing of the double pendulum as its run records it, 1000 rows; from row `bad_from` on,
// every value but the time holds `bad`.
Recording SwingWithBadTail(size_t bad_from, double bad) {
  Recording rec({"time", "q:joint1", "q:joint2", "qd:joint1", "qd:joint2", "ee:x", "ee:y", "ee:z", "E:kin", "E:spring",
                 "E:gravity", "E:total"});
  for (size_t k = 0; k < 1000; ++k) {
    const double t = 0.001 * k, q1 = 0.8 * std::sin(7 * t), q2 = 0.6 * std::sin(9 * t + 0.5);
    double row[] = {t, q1, q2, 5.6 * std::cos(7 * t), 5.4 * std::cos(9 * t + 0.5), std::sin(q1) + std::sin(q1 + q2), 0,
                    -std::cos(q1) - std::cos(q1 + q2), 1 + std::sin(t), 1 - std::sin(t), -2 + t, 0.5};
    if (k >= bad_from) std::fill(row + 1, row + 12, bad);
    rec.Append(row);
  }
  return rec;
}

// The picture's series hold no value a figure cannot draw, hold the good rows' points when
// there are any (`expect_curve`), and its axes span what those points span, not the bad tail;
// then it is written as a PNG and read back.
int Verdict(const PaperFigure& fig, bool expect_curve) {
  size_t finite = 0;
  for (const PaperPanel& p : fig.panels) {
    for (const PaperSeries& s : p.series) {
      for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
        if (!std::isnan(s.x[k]) && !Plottable(s.x[k])) return kBadValueKept;
        if (!std::isnan(s.y[k]) && !Plottable(s.y[k])) return kBadValueKept;
        finite += std::isfinite(s.x[k]) && std::isfinite(s.y[k]);
      }
    }
  }
  if (expect_curve && finite < 500) return kNoCurve;  // 600 good rows of each curve
  for (const PanelPlacement& p : PlaceFigure(fig).panels) {
    // the good rows are within ±100 of anything: an axis beyond that holds the bad tail
    for (const TickAxis* a : {&p.x, &p.y}) {
      if (!(a->lo < a->hi) || std::fabs(a->lo) > 1e3 || std::fabs(a->hi) > 1e3) return kRangeBlownUp;
    }
  }
  const std::string png = test::TempDir("nonfinite").string() + "/figure.png";
  WritePaperFigure(png, fig, FigureFormat::kPng);
  return ReadPng(png).width > 0 ? kDrawn : kNoPicture;
}

// Composes `figure` from the recording and the fig02 coupled run, in a child, for each bad tail.
void ExpectDrawsWithBadRows(const std::function<PaperFigure(const Recording&, const Scenario&)>& figure) {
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
      const Scenario s = LoadScenarioFile(test::SourcePath("scenarios/fig02_free_oscillation.yaml")).variants.front();
      return Verdict(figure(SwingWithBadTail(c.bad_from, c.bad), s), c.curve);
    });
    EXPECT_EQ(code, kDrawn) << c.what << " (126 = threw, 142 = killed by the alarm: the figure did not finish)";
  }
}

TEST(RenderNonFinite, EePathDrawsAroundNaNAndInfRows) {
  ExpectDrawsWithBadRows([](const Recording& rec, const Scenario& s) { return RunEePath(rec, s); });
}

TEST(RenderNonFinite, PhasePortraitDrawsAroundNaNAndInfRows) {
  ExpectDrawsWithBadRows([](const Recording& rec, const Scenario& s) { return RunPhasePortrait(rec, s, {}); });
}

TEST(RenderNonFinite, TimeSeriesDrawsAroundNaNAndInfValues) {
  ExpectDrawsWithBadRows([](const Recording& rec, const Scenario& s) { return RunTimeSeries(rec, s, {}); });
}

}  // namespace
}  // namespace xstiff
