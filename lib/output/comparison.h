// A scenario file's comparison across its variants, after all its runs:
//   DIR/<scenario>/comparison.json, comparison.md   metric × variant with expectations (+ sweep tables)
#pragma once

#include <string>
#include <vector>

#include "output/output_layout.h"
#include "run/variant_outcome.h"
#include "scenario/scenario.h"

namespace xstiff {

void WriteComparison(const ScenarioFolder& folder, const ScenarioFile& file,
                     const std::vector<VariantOutcome>& outcomes);

// A plain-text table of the comparison for the terminal.
std::string ComparisonTable(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes);

}  // namespace xstiff
