// The paper-layout figures: nice ticks, no overlapping text on any shipped figure, the SVG and
// PDF fix-ups (plot/paper_*.h, figures/paper_figures.h). The three formats written to disk:
// tests/e2e/paper_figures_test.cc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "figures/paper_figures.h"
#include "figures/run_pictures.h"
#include "plot/paper_layout.h"
#include "plot/paper_plot.h"
#include "synthetic_paper_runs.h"

namespace xstiff {
namespace {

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
  // Figs. 2 (two files), 3|4, 5|6, 7-8, 10, 12, the slingshot and the two variable-stiffness files
  ASSERT_EQ(shipped.size(), 10u);
  for (const test::Shipped& s : shipped) {
    SCOPED_TRACE(s.file.name);
    // every variant the figure puts side by side exists in the file
    for (const std::string& v : s.spec->variants) {
      const bool found = std::any_of(s.file.variants.begin(), s.file.variants.end(), [&](const Scenario& sc) {
        return (s.file.sweep.empty() ? sc.variant : sc.base_variant) == v;
      });
      EXPECT_TRUE(found) << v;
    }
    for (const auto& [offset, amplitude] : {std::pair{0.0, 1.0}, std::pair{22.652, 0.002}, std::pair{0.0, 1e-9},
                                            std::pair{-80.0, 3e5}, std::pair{0.0, 0.0}, std::pair{0.0, 0.044}}) {
     for (int part = 0; part <= static_cast<int>(s.spec->parts.size()); ++part) {
      SCOPED_TRACE(std::to_string(offset) + " ± " + std::to_string(amplitude) + ", part " + std::to_string(part));
      const PaperFigure fig = BuildPaperFigure(*s.spec, s.file, test::SyntheticRuns(s, offset, amplitude), part);
      ASSERT_FALSE(fig.panels.empty());
      for (const PaperPanel& p : fig.panels) {
        EXPECT_FALSE(p.series.empty()) << p.title;  // the builder found its columns
        for (const PaperSeries& series : p.series) EXPECT_FALSE(series.x.empty()) << p.title << ": " << series.label;
        EXPECT_NE(p.x_label.find('('), std::string::npos) << "units on " << p.x_label;
        EXPECT_NE(p.y_label.find('('), std::string::npos) << "units on " << p.y_label;
      }
      const PaperLayout layout = LayOutPaperFigure(fig);
      // at least two labelled ticks on every axis: one tick gives no scale (fig02_gravity's
      // ±0.04 rad in a half-column panel once thinned to a lone "0")
      const FigurePlacement placed = PlaceFigure(fig);
      for (size_t k = 0; k < placed.panels.size(); ++k) {
        EXPECT_GE(placed.panels[k].x.labels.size(), 2u) << fig.panels[k].title << ": x";
        EXPECT_GE(placed.panels[k].y.labels.size(), 2u) << fig.panels[k].title << ": y";
      }
      for (const std::string& problem : LayoutProblems(layout)) ADD_FAILURE() << problem;
     }
    }
  }
}

// Issue 28: at one column's width (3.5 in) the text came out at 3.5 pt. Every kind, every
// part, at both widths: the page is the declared width, the text 8 pt, no title baked in,
// a caption that names the figure, and a page no taller than a journal's (9.5 in; the
// combined figures excepted, whose parts are files of their own). A run's own pictures too.
TEST(PaperFigures, EveryFigureIsItsDeclaredWidthWithEightPointText) {
  for (const test::Shipped& shipped : test::ShippedFigures()) {
    for (const FigureWidth width : {FigureWidth::kColumn, FigureWidth::kText}) {
      test::Shipped s = shipped;
      s.file.report.figure_width = width;
      for (int part = 0; part <= static_cast<int>(s.spec->parts.size()); ++part) {
        SCOPED_TRACE(s.file.name + ", part " + std::to_string(part) + (width == FigureWidth::kText ? ", text" : ", column"));
        const PaperFigure fig = BuildPaperFigure(*s.spec, s.file, test::SyntheticRuns(s, 0, 1), part);
        const FigurePlacement place = PlaceFigure(fig);
        EXPECT_DOUBLE_EQ(place.width_pt, width == FigureWidth::kText ? 7.16 * 72 : 3.5 * 72);
        EXPECT_NEAR(place.font_pt, 8.0, 0.05);
        // the combined fig03_04, fig05_06 stay (file names are a contract); their parts fit a page
        if (part > 0 || s.spec->parts.empty()) {
          EXPECT_LE(place.height_pt, 9.5 * 72);
        }
        EXPECT_TRUE(fig.title.empty()) << fig.title;
        EXPECT_NE(fig.caption.find(s.spec->stem == "slingshot" ? "Slingshot" : "Fig"), std::string::npos) << fig.caption;
        for (const PlacedText& t : place.texts) {
          EXPECT_DOUBLE_EQ(t.scale, 1.0) << t.text;  // every text at the one size
          EXPECT_EQ(t.text.find("coupled_"), std::string::npos) << t.text;  // words, not variant ids
        }
      }
    }
  }

  // A run's own pictures (figures/run_pictures.h) are screen figures of the same text: the
  // text width, 8 pt, no text over other text or off the page; for every shipped figure's
  // first run, and for seven joints (a Panda: more curves than colours, two legend rows).
  for (const test::Shipped& shipped : test::ShippedFigures()) {
    for (const size_t many : {size_t{0}, size_t{7}}) {
      Scenario s = shipped.file.variants.front();
      std::vector<std::string> joints = s.joints.empty() ? std::vector<std::string>{"joint1", "joint2"} : s.joints;
      if (many > 0) {
        joints.clear();
        for (size_t j = 1; j <= many; ++j) joints.push_back("joint" + std::to_string(j));
        s.joints = joints;
      }
      const Recording rec = test::Synthetic(joints, 0, 1, 0.7);
      for (const auto& [name, fig] : {std::pair{"phase_portrait", RunPhasePortrait(rec, s, {})},
                                      std::pair{"ee_path", RunEePath(rec, s)}, std::pair{"timeseries", RunTimeSeries(rec, s, {})}}) {
        SCOPED_TRACE(shipped.file.name + ", " + name + ", " + std::to_string(joints.size()) + " joints");
        ASSERT_FALSE(fig.panels.empty());
        const FigurePlacement place = PlaceFigure(fig);
        EXPECT_DOUBLE_EQ(place.width_pt, 7.16 * 72);
        EXPECT_NEAR(place.font_pt, 8.0, 0.05);
        EXPECT_LE(place.height_pt, 9.5 * 72);
        for (const PlacedText& t : place.texts) EXPECT_DOUBLE_EQ(t.scale, 1.0) << t.text;
        for (const PaperPanel& p : fig.panels) {
          EXPECT_FALSE(p.series.empty()) << p.title;
          EXPECT_NE(p.x_label.find('('), std::string::npos) << "units on " << p.x_label;
          EXPECT_NE(p.y_label.find('('), std::string::npos) << "units on " << p.y_label;
        }
        for (const std::string& problem : LayoutProblems(LayOutPaperFigure(fig))) ADD_FAILURE() << problem;
      }
    }
  }
}

// The legend says what each side is from its law, not its id; coupled is one colour and
// uncoupled another in every figure.
TEST(PaperFigures, LegendsNameTheLawAndKeepOneColourPerSide) {
  const std::vector<test::Shipped> shipped = test::ShippedFigures();
  const PaperFigure fig02 = BuildPaperFigure(*shipped[0].spec, shipped[0].file, test::SyntheticRuns(shipped[0], 0, 1));
  // with the panel's letter, which the caption names the law by
  EXPECT_EQ(fig02.panels[0].title, "(a) coupled, K(q) = 50·M(q)");
  EXPECT_EQ(fig02.panels[1].title, "(b) uncoupled, K = diag(50, 50)");
  EXPECT_NE(fig02.caption.find("(a) coupled, K(q) = 50·M(q); (b) uncoupled"), std::string::npos) << fig02.caption;
  EXPECT_EQ(fig02.panels[0].series[0].label, "joint 1");
  for (const test::Shipped& s : shipped) {
    if (s.spec->kind != PaperKind::kJointPhases) continue;
    const PaperFigure fig = BuildPaperFigure(*s.spec, s.file, test::SyntheticRuns(s, 0, 1), 1);
    EXPECT_EQ(fig.panels[0].series[0].style, kCoupledStyle);
    EXPECT_EQ(fig.panels[1].series[0].style, kUncoupledStyle);
    EXPECT_EQ(fig.panels[0].series[0].dash, 0);  // a dense orbit: solid
    EXPECT_EQ(fig.panels[0].series[0].label, "coupled, K(q) = 10·M(q)");
    EXPECT_EQ(fig.panels[1].series[0].label, "uncoupled, K = diag(10, 10, 10)");
  }
}

// The throws show the control with its bounds and the end effector's speed.
TEST(PaperFigures, ThrowsHaveAControlPanelWithBoundsAndASpeedPanel) {
  for (const test::Shipped& s : test::ShippedFigures()) {
    if (s.spec->kind != PaperKind::kThrow) continue;
    const PaperFigure fig = BuildPaperFigure(*s.spec, s.file, test::SyntheticRuns(s, 0, 1));
    bool control = false, speed = false;
    for (const PaperPanel& p : fig.panels) {
      if (p.y_label.find("u (") == 0) control = !p.series.empty() && p.y_bounds.size() == 2 && p.y_bounds[0] < 0;
      if (p.y_label.find("v_EE") != std::string::npos) {
        speed = !p.series.empty();
        for (double v : p.series[0].y) EXPECT_GE(v, 0);
      }
    }
    EXPECT_TRUE(control) << s.spec->stem;
    EXPECT_TRUE(speed) << s.spec->stem;
  }
}

// Issue 30: a row per VSA design, its stiffness s(t) between its bounds first, then u, q̇ and
// v_EE, with the fixed spring of the same side beside the design's speed.
TEST(PaperFigures, VariableStiffnessRowsShowEachDesignsStiffnessWithinItsBounds) {
  int figures = 0;
  for (const test::Shipped& s : test::ShippedFigures()) {
    if (s.spec->kind != PaperKind::kVariableStiffness) continue;
    ++figures;
    const PaperFigure fig = BuildPaperFigure(*s.spec, s.file, test::SyntheticRuns(s, 0, 1));
    int designs = 0;
    for (const std::string& v : s.spec->variants) designs += PaperVariant(s.file, v)->optimal_control()->vsa ? 1 : 0;
    ASSERT_EQ(fig.rows, designs) << s.spec->stem;
    ASSERT_EQ(fig.columns, 4);
    for (int row = 0; row < fig.rows; ++row) {
      const PaperPanel& stiffness = fig.panels[row * 4];
      ASSERT_EQ(stiffness.y_bounds.size(), 2u);
      EXPECT_LT(stiffness.y_bounds[0], stiffness.y_bounds[1]);
      EXPECT_FALSE(stiffness.series.empty());
      EXPECT_TRUE(stiffness.y_label.find("λ (1/s²)") == 0 || stiffness.y_label.find("k (N·m/rad)") == 0) << stiffness.y_label;
      EXPECT_EQ(fig.panels[row * 4 + 1].y_bounds.size(), 2u);  // ±θ̇_max
      const PaperPanel& speed = fig.panels[row * 4 + 3];
      ASSERT_EQ(speed.series.size(), 2u) << speed.title;  // the design and its fixed spring
      EXPECT_EQ(speed.series[1].style, 6);                  // the fixed spring in grey
      EXPECT_NE(speed.series[0].style, 6);
    }
    EXPECT_NE(fig.caption.find("Rows: (a) coupled VSA"), std::string::npos) << fig.caption;
  }
  EXPECT_EQ(figures, 2);  // Fig. 10's and Fig. 12's four ways
}

// The push and the hold are shaded (from the scenario's timing).
TEST(PaperFigures, InteractionIntervalsAreShaded) {
  for (const test::Shipped& s : test::ShippedFigures()) {
    if (s.spec->kind != PaperKind::kJointPhases && s.spec->kind != PaperKind::kEnergyTransfer) continue;
    const PaperFigure fig = BuildPaperFigure(*s.spec, s.file, test::SyntheticRuns(s, 0, 1));
    std::vector<PaperInterval> shaded = fig.intervals;
    for (const PaperPanel& p : fig.panels) shaded.insert(shaded.end(), p.intervals.begin(), p.intervals.end());
    ASSERT_FALSE(shaded.empty()) << s.spec->stem;
    for (const PaperInterval& in : shaded) EXPECT_LT(in.t0, in.t1);
    EXPECT_NE(fig.caption.find("Shaded"), std::string::npos) << fig.caption;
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
