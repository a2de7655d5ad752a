// Each metric's time window (run/metric_windows.h): every metric lands in exactly one window,
// and a virtual-coupling run tells its core metrics (from metrics.skip) from its motion metrics
// (from free_from), the pair issue 25 found in one table without a word.
#include <gtest/gtest.h>

#include "run/metric_windows.h"

namespace xstiff {
namespace {

std::string WindowOf(const std::vector<MetricWindow>& windows, const std::string& metric) {
  std::string found;
  int count = 0;
  for (const MetricWindow& w : windows) {
    for (const std::string& m : w.metrics) {
      if (m == metric) found = w.window, ++count;
    }
  }
  EXPECT_EQ(count, 1) << metric;
  return found;
}

TEST(MetricWindows, AVirtualRunStatesWhereEachMetricStarts) {
  Scenario s;
  s.kind = VirtualCouplingSpec{};
  s.metrics.skip = 0;
  const MetricValues metrics = {{"fit_min", 0.945}, {"fit_min_active", 1.0}, {"free_from", 0.3},
                                {"closure:joint2", 1e-5}, {"track_err_rms", 0.01}, {"distal_share_after", 0.96}};
  const std::vector<MetricWindow> windows = MetricWindows(s, metrics, 8.0);
  EXPECT_EQ(WindowOf(windows, "fit_min"), "metrics.skip = 0 s to the end (8 s)");
  EXPECT_EQ(WindowOf(windows, "fit_min_active"), "free_from = 0.3 s to the end (8 s)");
  EXPECT_EQ(WindowOf(windows, "closure:joint2"), "free_from = 0.3 s to the end (8 s)");
  EXPECT_EQ(WindowOf(windows, "track_err_rms"), "the whole run, 0 s to 8 s");
  EXPECT_EQ(WindowOf(windows, "distal_share_after"), "from the hold's end to the end (8 s)");
}

TEST(MetricWindows, AThrowsMetricsAreOverTheThrowAtItsEndOrItsLastQuarter) {
  Scenario s;
  s.kind = OptimalControlSpec{};
  s.metrics.skip = 0.1;
  const MetricValues metrics = {{"fit_min", 0.5}, {"ee_speed_final", 8.1}, {"e_cross_last_quarter:joint1", 9.0},
                                {"control_switches", 4}, {"ipopt_status", 0}};
  const std::vector<MetricWindow> windows = MetricWindows(s, metrics, 1.0);
  EXPECT_EQ(WindowOf(windows, "fit_min"), "metrics.skip = 0.1 s to the end (1 s)");
  EXPECT_EQ(WindowOf(windows, "ee_speed_final"), "at the throw's end T (the replay's last sample)");
  EXPECT_EQ(WindowOf(windows, "e_cross_last_quarter:joint1"), "the last quarter of the throw, [0.75 T, T]");
  EXPECT_EQ(WindowOf(windows, "control_switches"), "the throw, [0, T]");
  EXPECT_EQ(WindowOf(windows, "ipopt_status"), "the optimiser's solution (no time window)");
}

}  // namespace
}  // namespace xstiff
