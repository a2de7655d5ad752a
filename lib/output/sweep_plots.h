// DIR/<scenario>/sweep_<metric>.png (a ':' in the metric's name becomes '_') for a scenario
// file with a `sweep:`: the metric against the first numeric sweep axis (else the first, its
// values named on the axis), one line per variant as written and value of the other axes
// ("c, T=0.5"), so a trend such as directedness vs λ, coupled and uncoupled, is one picture.
#pragma once

#include <string>
#include <vector>

#include "output/variant_outputs.h"
#include "scenario/scenario.h"

namespace xstiff {

// Writes one plot per SweepMetrics(file) (figures/comparison_plots.h SweepFigure); a metric without
// a value anywhere is left out, and a grid needing more lines than colours writes none (a
// note on stderr says so: the tables in comparison.md hold the numbers).
// Also the loop_sweep figure of a file whose throws sweep their motor loop (loop_sweep_plot.h).
// Returns notes for the console (a metric with more lines than colours is not drawn).
std::vector<std::string> WriteSweepPlots(const ScenarioFolder& folder, const ScenarioFile& file,
                                         const std::vector<VariantOutcome>& outcomes);

}  // namespace xstiff
