// The one tick rule (plot/nice_ticks.h): the PLplot figures' ticks and the mjvFigure panels'
// axes come from the same 1-2-5 step search; and the plot leaf draws without GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "plot/nice_ticks.h"
#include "test_support.h"

namespace xstiff {
namespace {

bool IsNiceStep(double step) {
  const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  return std::fabs(m - 1) < 1e-6 || std::fabs(m - 2) < 1e-6 || std::fabs(m - 5) < 1e-6;
}

TEST(PaperTicks, AtMostSixNiceDistinctLabelsThatReadBackAsTheirValues) {
  // the ranges issue 15 found unreadable, and ordinary ones
  const double ranges[][2] = {{22.652, 22.6542}, {-10.9, 0.76}, {0, 1e-9},  {-0.4, 0.4}, {0, 80},
                              {1e5, 3.2e5},      {5, 5},        {-3, 2.5}, {-1e-4, 3e-4}, {0.999, 1.001}};
  for (const auto& r : ranges) {
    const TickAxis a = NiceTicks(r[0], r[1]);
    SCOPED_TRACE(std::to_string(r[0]) + " .. " + std::to_string(r[1]));
    ASSERT_GE(a.values.size(), 2u);
    EXPECT_LE(a.values.size(), 6u);
    EXPECT_TRUE(IsNiceStep(a.step)) << a.step;
    EXPECT_LE(a.lo, std::min(r[0], r[1]));
    EXPECT_GE(a.hi, std::max(r[0], r[1]));
    std::set<std::string> distinct(a.labels.begin(), a.labels.end());
    EXPECT_EQ(distinct.size(), a.labels.size());
    for (size_t k = 0; k < a.values.size(); ++k) {
      EXPECT_NEAR(std::stod(a.labels[k]) * std::pow(10.0, a.exponent), a.values[k], 0.011 * a.step) << a.labels[k];
      EXPECT_LE(a.labels[k].size(), 8u) << a.labels[k];  // "0.000000001" is what issue 15 saw
      EXPECT_GE(a.values[k], a.lo);
      EXPECT_LE(a.values[k], a.hi);
    }
  }
}

TEST(PaperTicks, TinyRangeIsLabelledInPowersOfTen) {
  const TickAxis a = NiceTicks(0, 1e-9);
  EXPECT_EQ(a.exponent, -9);  // ticks 0, 0.2, ..., 1 × 10⁻⁹
  EXPECT_EQ(a.labels.back(), "1.0");
  EXPECT_NE(ExponentSuffix(a.exponent).find("10#u-9#d"), std::string::npos);
}

// The one label rule (issue 28): the frames' panels and the PLplot figures write a tick the
// same way. 10⁻⁴ is below 10⁻³, so its labels get a factor; 2·10⁻⁴ → exponent −4, not the
// multiple of three the frames once used.
TEST(TickLabels, FewestDigitsThatTellTicksApartAndAFactorForTinyValues) {
  EXPECT_EQ(LabelTicks({-0.5, 0, 0.5, 1.0}, 0.5).labels, (std::vector<std::string>{"-0.5", "0.0", "0.5", "1.0"}));
  EXPECT_EQ(LabelTicks({0, 2, 4}, 2).labels, (std::vector<std::string>{"0", "2", "4"}));
  const TickLabels tiny = LabelTicks({-2e-4, 0, 2e-4}, 2e-4);
  EXPECT_EQ(tiny.exponent, -4);
  EXPECT_EQ(tiny.labels, (std::vector<std::string>{"-2", "0", "2"}));
  EXPECT_EQ(LabelTicks({0, 1e5, 2e5}, 1e5).exponent, 5);
  EXPECT_EQ(LabelTicks({0, 500, 1000}, 500).exponent, 0);
}

// The one spacing rule: half a text height between neighbouring labels, no less.
TEST(TickLabels, NeighboursKeepHalfATextHeightApart) {
  // labels 10 wide, text 4 high: centres 15 apart leave a gap of 5 ≥ 2; 11.9 leave 1.9
  EXPECT_TRUE(LabelsClear({0, 15, 30}, {10, 10, 10}, 4));
  EXPECT_TRUE(LabelsClear({0, 12}, {10, 10}, 4));
  EXPECT_FALSE(LabelsClear({0, 15, 26.9}, {10, 10, 10}, 4));
  EXPECT_TRUE(LabelsClear({5}, {10}, 4));  // one label has no neighbour
}

TEST(NiceAxisTest, RoundsOutwardToOneTwoFiveSteps) {
  const Axis a = NiceAxis(-0.83, 0.79, 6);
  EXPECT_DOUBLE_EQ(a.lo, -1.0);
  EXPECT_DOUBLE_EQ(a.hi, 1.0);
  EXPECT_LE(a.ticks, 6);
  EXPECT_EQ(a.decimals, 1);
  const Axis still = NiceAxis(0.3, 0.3);  // a joint at rest still gets a drawable axis
  EXPECT_LT(still.lo, 0.3);
  EXPECT_GT(still.hi, 0.3);
}

// The rounded-out axis as render/plot.cc (now mjv_figure.cc) computed it before the rule was one (issue 28): the
// first of 1, 2, 5, 10, 20 times the magnitude of (hi − lo)/(max_ticks − 1) that fits.
double OldMjvStep(double lo, double hi, int max_ticks) {
  const double raw = (hi - lo) / (max_ticks - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0}) {
    const double step = s * magnitude;
    const double a = std::floor(lo / step + 1e-9) * step, b = std::ceil(hi / step - 1e-9) * step;
    if (std::lround((b - a) / step) + 1 <= max_ticks) return step;
  }
  return NAN;
}

TEST(NiceStep, BothAxesTakeTheSameOneTwoFiveStepsAsBefore) {
  for (int max_ticks : {3, 5, 6, 7, 8}) {
    for (double lo : {-10.9, -0.83, -1e-4, 0.0, 0.3, 22.652}) {
      for (double span : {1e-6, 0.0022, 0.37, 1.0, 1.62, 11.66, 80.0, 2.2e5}) {
        const double hi = lo + span;
        SCOPED_TRACE(std::to_string(lo) + " .. " + std::to_string(hi) + ", " + std::to_string(max_ticks));
        const double step = NiceStep(lo, hi, max_ticks, TickSpan::kRoundedOut);
        EXPECT_EQ(step, OldMjvStep(lo, hi, max_ticks));
        const Axis a = NiceAxis(lo, hi, max_ticks);
        EXPECT_EQ(a.lo, std::floor(lo / step + 1e-9) * step);
        EXPECT_EQ(a.hi, std::ceil(hi / step - 1e-9) * step);
        EXPECT_LE(a.ticks, max_ticks);
        const TickAxis t = NiceTicks(lo, hi, max_ticks);
        EXPECT_DOUBLE_EQ(t.step, NiceStep(t.lo, t.hi, max_ticks, TickSpan::kInside));
      }
    }
  }
}

TEST(PlotLeaf, IncludesNoGlOsmesaOrMujocoRendering) {
  // lib/plot/ draws with PLplot alone (docs/architecture.md, layer 2)
  const std::regex forbidden(R"(^\s*#\s*include\s*[<"](GL/|EGL/|mujoco/|GLFW/|render/|output/|figures/))");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("lib/plot"))) {
    std::istringstream text(test::ReadText(entry.path()));
    ++files;
    for (std::string line; std::getline(text, line);) EXPECT_FALSE(std::regex_search(line, forbidden)) << entry.path() << ": " << line;
  }
  EXPECT_GE(files, 7);
}

}  // namespace
}  // namespace xstiff
