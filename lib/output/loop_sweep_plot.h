// DIR/<scenario>/loop_sweep.png|svg|pdf for a scenario file whose throws replay their optimum
// through a motor velocity loop over K_P: each variant's loop_sweep.csv read back and drawn
// as figures/loop_sweep_figure.h composes it.
#pragma once

#include <vector>

#include "output/output_layout.h"
#include "output/variant_outputs.h"
#include "scenario/scenario.h"

namespace xstiff {

// Writes the figure when some run of the file has a loop_sweep.csv; nothing otherwise.
void WriteLoopSweepPlot(const ScenarioFolder& folder, const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes);

}  // namespace xstiff
