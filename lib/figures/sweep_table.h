// A metric laid out along a scenario file's sweep: one row per grid point, one column per
// variant as written (c, u), so "directedness vs λ, coupled and uncoupled" reads down a column.
// Used by comparison.md/json, the reproduction report and the sweep plots.
#pragma once

#include <string>
#include <vector>

#include "run/variant_outcome.h"
#include "scenario/scenario.h"

namespace xstiff {

struct SweepTable {
  std::string metric;
  std::vector<std::string> axes;                    // axis names, the first columns
  std::vector<std::vector<SweepCoordinate>> points; // one per row, grid order
  std::vector<std::string> variants;                // value columns: the variants as written
  std::vector<std::vector<double>> values;          // [row][variant]; NaN where no run or no value
};

SweepTable MakeSweepTable(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes,
                          const std::string& metric);

// The metrics a sweep is laid out for: the report's metrics, else those with expectations,
// else every metric the runs have.
std::vector<std::string> SweepMetrics(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes);

std::string SweepTableMarkdown(const SweepTable& table);
std::string SweepTableHtml(const SweepTable& table);

}  // namespace xstiff
