// The paper-layout figures: nice ticks, no overlapping text on any shipped figure, the SVG and
// PDF fix-ups (render/paper_*.h, output/paper_figures.h). The three formats written to disk:
// tests/e2e/paper_figures_test.cc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "output/paper_figures.h"
#include "render/paper_layout.h"
#include "render/paper_plot.h"
#include "render/paper_ticks.h"
#include "synthetic_paper_runs.h"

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

TEST(PaperLayoutCheck, FindsOverlapsAndTextOffThePage) {
  PaperLayout layout;
  layout.boxes = {{0.1, 0.1, 0.2, 0.2, "a", "xtick"}, {0.15, 0.15, 0.3, 0.3, "b", "xtick"}};
  EXPECT_EQ(LayoutProblems(layout).size(), 1u);
  layout.boxes = {{0.1, 0.1, 0.2, 0.2, "a", "xtick"}, {0.2, 0.1, 0.3, 0.2, "b", "xtick"}};  // touching
  EXPECT_TRUE(LayoutProblems(layout).empty());
  layout.boxes = {{0.95, 0.1, 1.05, 0.2, "a", "ytick"}};
  EXPECT_EQ(LayoutProblems(layout).size(), 1u);
}

TEST(PaperFigures, EveryShippedFigureHasItsRunsAndNoOverlappingText) {
  const std::vector<test::Shipped> shipped = test::ShippedFigures();
  ASSERT_EQ(shipped.size(), 8u);  // Figs. 2 (two files), 3|4, 5|6, 7-8, 10, 12 and the slingshot
  for (const test::Shipped& s : shipped) {
    SCOPED_TRACE(s.spec->scenario);
    // every variant the figure puts side by side exists in the file
    for (const std::string& v : s.spec->variants) {
      const bool found = std::any_of(s.file.variants.begin(), s.file.variants.end(), [&](const Scenario& sc) {
        return (s.file.sweep.empty() ? sc.variant : sc.base_variant) == v;
      });
      EXPECT_TRUE(found) << v;
    }
    for (const auto& [offset, amplitude] : {std::pair{0.0, 1.0}, std::pair{22.652, 0.002}, std::pair{0.0, 1e-9},
                                            std::pair{-80.0, 3e5}, std::pair{0.0, 0.0}}) {
      SCOPED_TRACE(std::to_string(offset) + " ± " + std::to_string(amplitude));
      const PaperFigure fig = BuildPaperFigure(*s.spec, s.file, test::SyntheticRuns(s, offset, amplitude));
      ASSERT_FALSE(fig.panels.empty());
      for (const PaperPanel& p : fig.panels) {
        EXPECT_FALSE(p.series.empty()) << p.title;  // the builder found its columns
        for (const PaperSeries& series : p.series) EXPECT_FALSE(series.x.empty()) << p.title << ": " << series.label;
        EXPECT_NE(p.x_label.find('('), std::string::npos) << "units on " << p.x_label;
        EXPECT_NE(p.y_label.find('('), std::string::npos) << "units on " << p.y_label;
      }
      const PaperLayout layout = LayOutPaperFigure(fig);
      int ticks = 0;
      for (const TextBox& b : layout.boxes) ticks += b.kind == "xtick" || b.kind == "ytick";
      EXPECT_GE(ticks, 4 * static_cast<int>(fig.panels.size()));
      for (const std::string& problem : LayoutProblems(layout)) ADD_FAILURE() << problem;
    }
  }
}

TEST(PaperFigures, SvgSurfaceIdsAreRenumberedFromOne) {
  EXPECT_EQ(FixSvgSurfaceIds("<g id=\"surface201\"><use href=\"#surface201\"/><g id=\"surface7\">"),
            "<g id=\"surface1\"><use href=\"#surface1\"/><g id=\"surface2\">");
}

TEST(PaperFigures, PdfDatesBecomeFixedAndKeepTheirLength) {
  const std::string pdf = "x /CreationDate (D:20261215114503+01'00') y /ModDate (D:20261215114503Z) z";
  const std::string fixed = FixPdfDates(pdf);
  EXPECT_EQ(fixed.size(), pdf.size());
  EXPECT_NE(fixed.find("/CreationDate (D:20000101000000+00'00')"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("/ModDate (D:20000101000000Z)"), std::string::npos) << fixed;
}

}  // namespace
}  // namespace xstiff
