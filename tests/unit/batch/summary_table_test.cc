// summary.md and the console's batch table (batch_runner.h BatchSummaryTable): every column as
// wide as its longest entry, so the 22 runs of a sweep with long variant names stay in columns.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "batch/batch_runner.h"

namespace xstiff {
namespace {

TEST(SummaryTable, LongVariantNamesNeverRunIntoTheStatusColumn) {
  BatchResult result;
  for (int i = 0; i < 22; ++i) {
    BatchRow row;
    row.scenario = i < 11 ? "fig02_free_oscillation_with_a_long_scenario_name" : "fig09_sweep";
    row.variant = "gravity_aware_small_lambda=" + std::to_string(i) + (i % 2 ? "_coupled_fixed_point" : "");
    row.status = i % 3 ? RunStatus::kPassed : RunStatus::kSolverFailed;
    row.wall_seconds = i;
    result.rows.push_back(row);
  }
  std::istringstream table(BatchSummaryTable(result, 3));
  std::string header;
  std::getline(table, header);
  const size_t variant_at = header.find("variant"), status_at = header.find("status"), wall_at = header.find("wall s");
  ASSERT_NE(status_at, std::string::npos);
  for (int i = 0; i < 22; ++i) {
    std::string line;
    std::getline(table, line);
    const BatchRow& row = result.rows[i];
    // each entry starts where its header does, and a blank ends the column before it
    EXPECT_EQ(line.substr(0, row.scenario.size()), row.scenario) << line;
    EXPECT_EQ(line.substr(variant_at, row.variant.size()), row.variant) << line;
    EXPECT_EQ(line[variant_at - 1], ' ') << line;
    EXPECT_EQ(line[status_at - 1], ' ') << line;
    EXPECT_EQ(line.substr(status_at, std::string(RunStatusName(row.status)).size()), RunStatusName(row.status)) << line;
    EXPECT_EQ(line[wall_at - 1], ' ') << line;
  }
}

}  // namespace
}  // namespace xstiff
