#include "run/metric_windows.h"

#include <cstdio>
#include <map>

namespace xstiff {
namespace {

std::string Seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g s", t);
  return text;
}

bool StartsWith(const std::string& name, const char* prefix) { return name.rfind(prefix, 0) == 0; }

// the window of one metric, by the code that computes it (metrics/run_metrics.cc,
// virtual/virtual_metrics.cc, ocp/throw_metrics.cc)
std::string WindowOf(const Scenario& s, const MetricValues& metrics, const std::string& name, double stop_time) {
  const std::string end = " to the end (" + Seconds(stop_time) + ")";
  const std::string core = "metrics.skip = " + Seconds(s.metrics.skip) + end;
  // the core metrics of every run (metrics/run_metrics.h, metric_names.h)
  for (const char* prefix : {"fit:", "omega:", "still:"}) {
    if (StartsWith(name, prefix)) return core;
  }
  for (const char* core_name : {"fit_min", "freq_spread", "mode_energy_share", "directedness_q", "directedness_ee",
                                "orbit_closure", "energy_drift"}) {
    if (name == core_name) return core;
  }
  // a motor side's predicted 2n modes (dynamics/motor_modes.h)
  if (StartsWith(name, "motor_mode_")) return "the linearised 2n-DoF system at q_ref (no time window)";
  if (std::holds_alternative<OptimalControlSpec>(s.kind)) {
    // the motor velocity loop's readings against the ideal replay (ocp/loop_sweep.h)
    if (name == "motor_ee_speed_ideal" || name == "motor_speed_error") return "at the throw's end T (the replay's last sample)";
    if (name == "motor_replay_timestep") return "the loop replay's step (no time window)";
    if (name == "loop_convergence_rate" || StartsWith(name, "loop_kp_") || name == "loop_speed_error_max_kp") {
      return "over the loop_sweep's K_P, each at the throw's end T";
    }
    if (name == "loop_tau_peak_1pct") return "the throw, [0, T], at loop_kp_speed_1pct";
    if (name == "loop_tau_peak_max_kp") return "the throw, [0, T], at the loop_sweep's largest K_P";
    if (StartsWith(name, "e_cross_last_quarter")) return "the last quarter of the throw, [0.75 T, T]";
    if (StartsWith(name, "ee_speed") || name == "kinetic_fraction_final" || StartsWith(name, "replay_")) {
      return "at the throw's end T (the replay's last sample)";
    }
    if (StartsWith(name, "ipopt_") || name == "objective" || name == "constraint_violation" ||
        StartsWith(name, "multistart_") || name == "exact_derivatives") {
      return "the optimiser's solution (no time window)";
    }
    return "the throw, [0, T]";
  }
  if (!std::holds_alternative<VirtualCouplingSpec>(s.kind)) return core;
  auto free_from = metrics.find("free_from");
  const std::string from_free =
      "free_from = " + (free_from != metrics.end() ? Seconds(free_from->second) : std::string("?")) + end;
  for (const char* prefix : {"ee_straightness", "ee_planarity", "ee_align_", "fit_min_active", "omega_common",
                             "freq_spread_active", "closure:", "ellipse_"}) {
    if (StartsWith(name, prefix)) return from_free;
  }
  if (name == "distal_share_before") return "one nominal period before the hold begins";
  if (name == "distal_share_after") return "from the hold's end to the end (" + Seconds(stop_time) + ")";
  if (StartsWith(name, "release_angle_") || name == "draw_displacement") return "the release of the draw (the slingshot's hold)";
  return "the whole run, 0 s to " + Seconds(stop_time);
}

}  // namespace

std::vector<MetricWindow> MetricWindows(const Scenario& s, const MetricValues& metrics, double stop_time) {
  std::map<std::string, std::vector<std::string>> by_window;
  std::vector<std::string> order;
  for (const auto& [name, value] : metrics) {
    const std::string window = WindowOf(s, metrics, name, stop_time);
    if (!by_window.count(window)) order.push_back(window);
    by_window[window].push_back(name);
  }
  std::vector<MetricWindow> out;
  for (const std::string& window : order) out.push_back({window, by_window[window]});
  return out;
}

}  // namespace xstiff
