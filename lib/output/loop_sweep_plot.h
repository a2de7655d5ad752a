// DIR/<scenario>/loop_sweep.png|svg|pdf for a scenario file whose throws replay their optimum
// through a motor velocity loop over K_P (`motors.loop_sweep`, ocp/loop_sweep.h): the end-
// effector speed's error against the ideal motors, and the peak motor torque, both over K_P on
// log axes, one line per variant (the law in words and B), the Panda's 87 N·m drawn across.
#pragma once

#include <string>
#include <vector>

#include "output/output_layout.h"
#include "output/variant_outputs.h"
#include "scenario/scenario.h"

namespace xstiff {

// The Panda's joint torque limit of joints 1-4 (N·m, ../shared/reference/panda.md §3, FDOC):
// what a real drive of that class can give.
constexpr double kPandaTorqueLimit = 87;

// Writes the figure when some run of the file has a loop_sweep.csv; nothing otherwise.
void WriteLoopSweepPlot(const ScenarioFolder& folder, const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes);

}  // namespace xstiff
