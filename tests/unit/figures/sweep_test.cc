// The sweep table (figures/sweep_table.h): a metric laid out along a sweep's grid, a column per
// variant as written. Loading `sweep:` grids and the tables a batch writes: tests/e2e/sweep_test.cc.
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace xstiff
