// The sweep table (figures/sweep_table.h): a metric laid out along a sweep's grid, a column per
// variant as written. Loading `sweep:` grids and the tables a batch writes: tests/e2e/sweep_test.cc.
#include <gtest/gtest.h>

#include <cmath>

#include "figures/comparison_plots.h"
#include "figures/sweep_table.h"
#include "scenario/scenario.h"

namespace xstiff {
namespace {

TEST(SweepTable, LaysAMetricOutAlongTheGridWithAColumnPerVariantAsWritten) {
  ScenarioFile file;
  file.base_variants = {"c", "u"};
  file.sweep = {{"lambda", {"10", "50"}, {10, 50}}};
  std::vector<VariantOutcome> outcomes;
  for (const std::string base : {"c", "u"}) {
    for (int i = 0; i < 2; ++i) {
      Scenario s;
      s.base_variant = base;
      s.sweep = {{"lambda", file.sweep[0].labels[i], file.sweep[0].values[i]}};
      s.variant = SweepRunName(base, SweepPointLabel(s.sweep));
      file.variants.push_back(s);
      VariantOutcome o;
      o.scenario = s;
      o.metrics["directedness_ee"] = (base == std::string("c") ? 0.9 : 0.2) + i * 0.01;
      outcomes.push_back(o);
    }
  }
  outcomes.pop_back();  // u at λ = 50 did not run
  const SweepTable t = MakeSweepTable(file, outcomes, "directedness_ee");
  ASSERT_EQ(t.points.size(), 2u);
  EXPECT_EQ(t.values[0][0], 0.9);
  EXPECT_EQ(t.values[1][0], 0.91);
  EXPECT_EQ(t.values[0][1], 0.2);
  EXPECT_TRUE(std::isnan(t.values[1][1]));
  EXPECT_EQ(SweepTableMarkdown(t),
            "**directedness_ee** over the sweep\n\n| lambda | c | u |\n|---|---|---|\n| 10 | 0.9 | 0.2 |\n"
            "| 50 | 0.91 | — |\n");
}

// A sweep table of `variants` columns over `x` (numbers) and a second axis of `others` values.
SweepTable TableOf(ScenarioFile& file, size_t variants, size_t others) {
  file.sweep = {{"lambda", {"10", "50"}, {10, 50}}, {"pose", {}, {}}};
  for (size_t k = 0; k < others; ++k) {
    file.sweep[1].labels.push_back("p" + std::to_string(k));
    file.sweep[1].values.push_back(NAN);
  }
  SweepTable t;
  t.metric = "directedness_ee";
  t.axes = {"lambda", "pose"};
  for (size_t v = 0; v < variants; ++v) t.variants.push_back("v" + std::to_string(v));
  for (size_t i = 0; i < 2; ++i) {
    for (size_t k = 0; k < others; ++k) {
      t.points.push_back({{"lambda", file.sweep[0].labels[i], file.sweep[0].values[i]},
                          {"pose", file.sweep[1].labels[k], NAN}});
      t.values.push_back(std::vector<double>(variants, 0.5 + 0.01 * k));
    }
  }
  return t;
}

// Lines are told apart by colour (the law) and then dash; the 8-colour cap of the old
// mjvFigure plots is gone: twelve variants draw, each line its own look.
TEST(SweepFigure, TwelveVariantsEachGetALookOfTheirOwn) {
  ScenarioFile file;
  const PaperFigure fig = SweepFigure(file, TableOf(file, 12, 1), 0);
  ASSERT_EQ(fig.panels.front().series.size(), 12u);
  EXPECT_TRUE(AlikeSeries(fig.panels.front()).empty());
}

// One variant's lines share its colour and differ by dash: a fifth line would repeat the
// first's look, and the figure says so instead of drawing two lines a reader cannot tell apart.
TEST(SweepFigure, LinesBeyondTheDashesOfOneColourAreNamedAsAlike) {
  ScenarioFile file;
  const PaperFigure four = SweepFigure(file, TableOf(file, 1, 4), 0);
  EXPECT_TRUE(AlikeSeries(four.panels.front()).empty());
  const PaperFigure five = SweepFigure(file, TableOf(file, 1, 5), 0);
  const std::vector<std::string> alike = AlikeSeries(five.panels.front());
  ASSERT_EQ(alike.size(), 1u);
  EXPECT_EQ(alike[0], "'v0, pose = p4' looks like 'v0, pose = p0'");
}

}  // namespace
}  // namespace xstiff
