// The README's results row (scenario/results_row.h, report/results_table.h): placeholders parse,
// fill from the runs' metrics, and a value the runs lack is named, never printed as a number.
#include <gtest/gtest.h>

#include "report/results_table.h"

namespace xstiff {
namespace {

VariantOutcome Outcome(const std::string& variant, const std::string& base, MetricValues metrics) {
  VariantOutcome o;
  o.scenario.variant = variant;
  o.scenario.base_variant = base;
  o.metrics = std::move(metrics);
  return o;
}

ResultsRow Row(const std::string& line) {
  ResultsRow row;
  row.source = line;
  EXPECT_EQ(ParseResultsLine(line, row.numbers), "") << line;
  return row;
}

TEST(ResultsTable, FillsValuesExtremesAndGridCounts) {
  const std::vector<VariantOutcome> runs = {
      Outcome("c_T=0.5", "c", {{"ee_speed_final", 8.06}, {"closure:joint2", 3e-5}}),
      Outcome("c_T=1.0", "c", {{"ee_speed_final", 9.123}, {"closure:joint2", 1e-5}}),
      Outcome("u_T=0.5", "u", {{"ee_speed_final", 11.13}})};
  // run names with dots split at the last '.', metric names with ':' stay whole
  EXPECT_EQ(FillResultsLine(Row("{c_T=1.0.ee_speed_final|3} vs {u_T=0.5.ee_speed_final}"), runs, {}), "9.12 vs 11");
  EXPECT_EQ(FillResultsLine(Row("≤ {max c.closure:joint2|1}, fastest {max c.ee_speed_final|4}"), runs, {}),
            "≤ 3e-05, fastest 9.123");
  EXPECT_EQ(FillResultsLine(Row("{min c.ee_speed_final}"), runs, {}), "8.1");
  const std::vector<std::vector<ClaimAtPoint>> points = {{{"noise=0", true, true}, {"noise=0.1", true, true},
                                                          {"noise=0.5", false, true}, {"noise=1", true, true}}};
  EXPECT_EQ(FillResultsLine(Row("{holds 1}; up to {upto 1}"), runs, points), "3 of 4; up to noise=0.1");
}

TEST(ResultsTable, AMissingValueIsNamedNotPrinted) {
  const std::vector<VariantOutcome> runs = {Outcome("c", "c", {{"speed", 8.0}}), Outcome("u", "u", {})};
  EXPECT_EQ(FillResultsLine(Row("{u.speed} and {max u.speed}"), runs, {}), "missing (u.speed) and missing (u.speed)");
  EXPECT_EQ(FillResultsLine(Row("{gone.speed}"), runs, {}), "missing (gone.speed)");
}

TEST(ResultsTable, MalformedPlaceholdersAreNamed) {
  std::vector<ResultsField> fields;
  EXPECT_NE(ParseResultsLine("speed {coupled}", fields).find("{coupled}: expected {RUN.METRIC}"), std::string::npos);
  EXPECT_NE(ParseResultsLine("{a.b|9}", fields).find("1 to 6"), std::string::npos);
  EXPECT_NE(ParseResultsLine("{holds x}", fields).find("claim number"), std::string::npos);
  EXPECT_NE(ParseResultsLine("open {a.b", fields).find("'{' without its '}'"), std::string::npos);
  EXPECT_NE(ParseResultsLine("close a.b}", fields).find("'}' without its '{'"), std::string::npos);
  EXPECT_EQ(ParseResultsLine("plain text, no numbers", fields), "");
}

TEST(ResultsTable, TheTableCarriesTheReadmeMarkers) {
  const std::string md = ResultsTableMarkdown({{"Fig. 2", "reproduced", "spread 2e-13"}});
  EXPECT_EQ(md.rfind(kResultsBegin, 0), 0u);
  EXPECT_NE(md.find("| Fig. 2 | reproduced | spread 2e-13 |\n"), std::string::npos);
  EXPECT_NE(md.find(kResultsEnd), std::string::npos);
}

}  // namespace
}  // namespace xstiff
