// lib/output/output_layout: every output path, and names checked as path components.
#include "output/output_layout.h"

#include <gtest/gtest.h>

#include <functional>

#include "common/errors.h"

namespace xstiff {
namespace {

TEST(OutputLayout, BuildsThePathsOfTheOutputContract) {
  const OutputLayout out("results");
  EXPECT_EQ(out.SummaryJson(), "results/summary.json");
  EXPECT_EQ(out.SummaryMd(), "results/summary.md");
  EXPECT_EQ(out.ReportMd(), "results/report.md");
  EXPECT_EQ(out.ReportHtml(), "results/report.html");

  const ScenarioFolder scenario = out.ScenarioDir("fig02");
  EXPECT_EQ(scenario.dir(), "results/fig02");
  EXPECT_EQ(scenario.ComparisonJson(), "results/fig02/comparison.json");
  EXPECT_EQ(scenario.ComparisonMd(), "results/fig02/comparison.md");
  EXPECT_EQ(scenario.PhaseCompare(), "results/fig02/phase_compare.png");
  EXPECT_EQ(scenario.SweepPlot("directedness"), "results/fig02/sweep_directedness.png");
  EXPECT_EQ(scenario.CompareFrames(), "results/fig02/compare/frames");
  EXPECT_EQ(scenario.CompareVideo(), "results/fig02/compare/video.mp4");

  const VariantFolder run = out.VariantDir("fig02", "coupled");
  EXPECT_EQ(run.dir(), "results/fig02/coupled");
  EXPECT_EQ(run.Timeseries(false), "results/fig02/coupled/timeseries.csv");
  EXPECT_EQ(run.Timeseries(true), "results/fig02/coupled/timeseries.diverged.csv");
  EXPECT_EQ(run.Metrics(), "results/fig02/coupled/metrics.json");
  EXPECT_EQ(run.ScenarioYaml(), "results/fig02/coupled/scenario.yaml");
  EXPECT_EQ(run.PhasePortrait(), "results/fig02/coupled/phase_portrait.png");
  EXPECT_EQ(run.EePath(), "results/fig02/coupled/ee_path.png");
  EXPECT_EQ(run.TimeseriesFigure(), "results/fig02/coupled/timeseries.png");
  EXPECT_EQ(run.Frames(), "results/fig02/coupled/frames");
  EXPECT_EQ(run.Video(), "results/fig02/coupled/video.mp4");
}

// The strings are those fs::path joins give, so the root is kept as written.
TEST(OutputLayout, KeepsTheRootAsWritten) {
  EXPECT_EQ(OutputLayout("/tmp/out/").VariantDir("s", "v").dir(), "/tmp/out/s/v");
  EXPECT_EQ(OutputLayout("./out").ScenarioDir("s").dir(), "./out/s");
  EXPECT_EQ(OutputLayout(".").SummaryJson(), "./summary.json");
}

TEST(OutputLayout, AcceptsEveryNameTheLoaderAllows) {
  const OutputLayout out("out");
  // variant names of a sweep: "<variant>_<axis>=<label>", labels may hold '+' and '.'
  EXPECT_EQ(out.VariantDir("fig05.sweep", "c_lambda=1.5e+2_T=0.5").dir(), "out/fig05.sweep/c_lambda=1.5e+2_T=0.5");
  EXPECT_EQ(out.VariantDir("a..b", "...").dir(), "out/a..b/...");  // only "." and ".." themselves are refused
}

void ExpectRefused(const std::function<void()>& build, const std::string& fragment) {
  try {
    build();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(OutputLayout, RefusesNamesThatAreNoFolderOfTheirOwn) {
  const OutputLayout out("out");
  ExpectRefused([&] { out.ScenarioDir(""); }, "'' cannot be a scenario name in the output folder out: it is empty");
  ExpectRefused([&] { out.ScenarioDir("."); }, "'.' cannot be a scenario name");
  ExpectRefused([&] { out.VariantDir("s", ".."); }, "'..' cannot be a variant name");
  ExpectRefused([&] { out.VariantDir("s", ""); }, "variant name");
}

TEST(OutputLayout, RefusesNamesThatLeadOutsideTheRoot) {
  const OutputLayout out("out");
  ExpectRefused([&] { out.ScenarioDir("/etc"); }, "leads outside the output folder");
  ExpectRefused([&] { out.ScenarioDir("a/../.."); }, "leads outside the output folder");
  ExpectRefused([&] { out.VariantDir("s", "../../x"); }, "leads outside the output folder");
  ExpectRefused([&] { out.ScenarioDir("s").SweepPlot("/../../x"); }, "leads outside the output folder");
  ExpectRefused([&] { out.VariantDir("s", "a/.."); }, "leads outside the output folder");  // out itself
}

TEST(OutputLayout, LexicallyInsideComparesNormalisedPaths) {
  EXPECT_TRUE(LexicallyInside("out", "out/a"));
  EXPECT_TRUE(LexicallyInside("out/", "out/a/b"));
  EXPECT_TRUE(LexicallyInside("./out", "out/a"));
  EXPECT_TRUE(LexicallyInside(".", "a"));
  EXPECT_TRUE(LexicallyInside("/tmp/x", "/tmp/x/y/../z"));
  EXPECT_FALSE(LexicallyInside("out", "out"));
  EXPECT_FALSE(LexicallyInside("out", "out/a/../"));
  EXPECT_FALSE(LexicallyInside("out", "out/../a"));
  EXPECT_FALSE(LexicallyInside("out", "outside/a"));
  EXPECT_FALSE(LexicallyInside("out", "/out/a"));
  EXPECT_FALSE(LexicallyInside("/tmp/x", "/tmp/xy"));
}

}  // namespace
}  // namespace xstiff
