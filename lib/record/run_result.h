// What one run of any kind hands back: its recording and how it ended. Every run kind (free
// simulation, virtual coupling, optimal control) produces it; lib/run/ dispatches to them and
// turns it into a VariantOutcome with metrics and expectations.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "record/recording.h"

namespace xstiff {

struct RunResult {
  Recording recording;
  bool diverged = false;      // stopped early: no complete, trustworthy motion
  bool solver_failed = false; // ... because the optimiser failed (diverged is set too); status "solver_failed"
  double stop_time = 0;      // s, simulated time reached
  std::string reason;        // why the run stopped early
  std::vector<std::string> warnings;
  // metrics only a kind of run can compute (solver status, throw speed, tracking error),
  // merged into the run's metrics and checked by the same expectations
  std::map<std::string, double> extra_metrics;
};

}  // namespace xstiff
