// The time window each metric of a run is computed over, stated in metrics.json
// ("metric_windows") so a table that shows fit_min next to fit_min_active says why they differ
// (issue 25, 8: the core metrics start at metrics.skip, push included; the virtual-coupling
// ones at free_from). Windows are written as the scenario defines them, with the numbers this
// run had where the outcome knows them.
#pragma once

#include <string>
#include <vector>

#include "metrics/run_metrics.h"
#include "scenario/scenario.h"

namespace xstiff {

struct MetricWindow {
  std::string window;                // "metrics.skip = 0.3 s to the end (8 s)"
  std::vector<std::string> metrics;  // the run's metrics computed over it, sorted
};

// `metrics`: the run's metrics; `stop_time`: where its recording ends. Every metric lands in
// exactly one window; those no rule names read "the whole run".
std::vector<MetricWindow> MetricWindows(const Scenario& s, const MetricValues& metrics, double stop_time);

}  // namespace xstiff
