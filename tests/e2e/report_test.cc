// The reproduction report of a batch through the CLI, and claims naming unknown variants (the
// claims themselves: tests/unit/report/report_test.cc).
#include <gtest/gtest.h>

#include "report/claims.h"
#include "test_support.h"

namespace xstiff {
namespace {

TEST(Report, BatchThenReportGivesAVerdictPerFigure) {
  const auto dir = test::TempDir("report");
  const std::string file = test::SourcePath("scenarios/fig02_free_oscillation.yaml");
  ASSERT_EQ(test::RunCli("batch " + file + " --out " + dir.string()).exit_code, 0);
  const test::CliResult r = test::RunCli("report " + dir.string() + " --scenarios " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = test::ReadText(dir / "report.md");
  EXPECT_NE(md.find("| Fig. 2 | [fig02_free_oscillation]"), std::string::npos) << md;
  EXPECT_NE(md.find("**Verdict: reproduced.**"), std::string::npos) << md;
  EXPECT_NE(md.find("coupled.freq_spread = "), std::string::npos);
  EXPECT_NE(test::ReadText(dir / "report.html").find("<h2 id=\"fig02_free_oscillation\">"), std::string::npos);
  // the paper-layout figure, in all three formats, leads the section, under its verdict; each
  // run's own figures are a click away (links), not inline
  for (const char* ext : {"svg", "pdf", "png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "fig02_free_oscillation" / (std::string("fig02.") + ext))) << ext;
  }
  const size_t verdict = md.find("**Verdict: reproduced.**"), figure = md.find("![fig02_free_oscillation/fig02.png]");
  ASSERT_NE(figure, std::string::npos) << md;
  EXPECT_LT(verdict, figure);
  EXPECT_LT(figure, md.find("- *With K"));
  EXPECT_EQ(md.find("![fig02_free_oscillation/coupled/ee_path.png]"), std::string::npos);
  EXPECT_NE(md.find("[fig02_free_oscillation/coupled/ee_path.png](fig02_free_oscillation/coupled/ee_path.png)"),
            std::string::npos);
  const std::string html = test::ReadText(dir / "report.html");
  EXPECT_LT(html.find("<img src=\"fig02_free_oscillation/fig02.svg\""), html.find("<li><i>With K"));
  EXPECT_NE(html.find("<details><summary>Each run's own figures"), std::string::npos);
  // nothing to report on: a clear error
  const auto empty = test::TempDir("report_empty");
  EXPECT_EQ(test::RunCli("report " + empty.string() + " --scenarios " + file).exit_code, 2);
}

TEST(Report, ClaimsNamingUnknownVariantsAreRejectedAtLoad) {
  const auto dir = test::TempDir("report_bad");
  test::WriteText(dir / "s.yaml", "model: " + test::SourcePath("models/double_pendulum.xml") +
                                      "\nstiffness: {law: none}\nreport:\n  claims:\n    - text: x\n      checks: "
                                      "[{variant: ghost, metric: fit_min, min: 1}]\n");
  const test::CliResult r = test::RunCli("check " + (dir / "s.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("s.yaml:6:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown variant 'ghost'; expected one of: default"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace xstiff
