// The reproduction report: for every paper figure, the claim, the coupled-vs-uncoupled metric
// table, the verdict with its numbers, and the rendered figures found beside the outputs.
// DIR/report.md and a self-contained DIR/report.html (images referenced relative to DIR).
#pragma once

#include <string>
#include <vector>

#include "output/variant_outputs.h"

namespace xstiff {

// outcomes[i] belongs to files[i] (variants that have outputs; may be fewer than the file's).
void WriteReproductionReport(const OutputLayout& out, const std::vector<ScenarioFile>& files,
                             const std::vector<std::vector<VariantOutcome>>& outcomes);

}  // namespace xstiff
