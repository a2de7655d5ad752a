// The loop_sweep figure of a scenario file whose throws replay their optimum through a motor
// velocity loop over K_P (`motors.loop_sweep`, ocp/loop_sweep.h): the end-effector speed's
// error against the ideal motors, and the peak motor torque, both over K_P on log axes, one
// line per variant (the law in words and B), the Panda's 87 N·m drawn across.
#pragma once

#include <vector>

#include "plot/paper_figure.h"
#include "record/recording.h"
#include "scenario/scenario.h"

namespace xstiff {

// The Panda's joint torque limit of joints 1-4 (N·m, ../shared/reference/panda.md §3, FDOC):
// what a real drive of that class can give.
constexpr double kPandaTorqueLimit = 87;

// One variant's sweep: its loop_sweep.csv as read back (columns kp, speed_error, tau_peak,
// diverged).
struct LoopSweepRun {
  const Scenario* scenario;  // (not owned)
  Recording table;
};

// The figure of `runs` (in the file's variant order); empty panels when there are none.
PaperFigure LoopSweepFigure(const ScenarioFile& file, const std::vector<LoopSweepRun>& runs);

}  // namespace xstiff
