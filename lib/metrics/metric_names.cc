#include "metrics/metric_names.h"

namespace xstiff {

std::vector<std::string> MetricNames(const std::vector<std::string>& joints) {
  std::vector<std::string> names;
  for (const std::string& j : joints) names.push_back("fit:" + j);
  for (const std::string& j : joints) names.push_back("omega:" + j);
  for (const std::string& j : joints) names.push_back("still:" + j);
  // mode_energy_share: free simulations only (run/variant_outcome.cc); absent for the other kinds
  for (const char* name : {"fit_min", "freq_spread", "mode_energy_share", "directedness_q", "directedness_ee",
                           "orbit_closure", "energy_drift"}) {
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> ThrowMetricNames(const std::vector<std::string>& joints) {
  std::vector<std::string> names = {
      "ipopt_status",      "ipopt_iterations",       "objective",          "constraint_violation",
      "multistart_successes", "multistart_speed_min", "multistart_speed_spread", "multistart_at_best", "exact_derivatives", "ee_speed_final",      "ee_speed_replay",    "replay_speed_error",
      "replay_state_error", "replay_q_error_max", "replay_constraint_steps",    "ee_speed_rigid_bound", "ee_speed_ratio",
      "control_at_bound_fraction", "control_switches", "proximo_distal",   "kinetic_fraction_final"};
  for (const char* prefix : {"u_at_bound:", "u_switches:", "qd_peak_time:", "link_speed_peak_time:",
                             "e_cross_last_quarter:", "e_cross_last_quarter_mean:", "e_cross_last_quarter_ratio:"}) {
    for (const std::string& j : joints) names.push_back(prefix + j);
  }
  return names;
}

std::vector<std::string> MotorLoopMetricNames(bool loop_sweep) {
  std::vector<std::string> names = {"motor_replay_timestep", "motor_ee_speed_ideal", "motor_speed_error",
                                    "motor_peak_order_same", "motor_theta_lag_max", "motor_tracking_rms", "motor_tau_peak"};
  if (loop_sweep) {
    for (const char* name : {"loop_convergence_rate", "loop_kp_speed_1pct", "loop_tau_peak_1pct", "loop_kp_sequence", "loop_tau_peak_max_kp",
                             "loop_speed_error_max_kp"}) {
      names.push_back(name);
    }
  }
  return names;
}

std::vector<std::string> MotorModeMetricNames() {
  return {"motor_mode_omega_low", "motor_mode_omega_high", "motor_mode_spread"};
}

std::vector<std::string> MotorThrowMetricNames() { return {"motor_tau_peak", "motor_rate_peak"}; }

std::vector<std::string> VsaThrowMetricNames() {
  return {"vsa_stiffness_work", "vsa_motor_work", "vsa_s_min", "vsa_s_max", "vsa_s_final", "vsa_switches"};
}

std::vector<std::string> RefineMetricNames() { return {"ee_speed_coarse"}; }

std::vector<std::string> VirtualCouplingMetricNames(const std::vector<std::string>& active) {
  std::vector<std::string> names = {"ee_straightness", "ee_planarity", "ee_align_push", "ee_align_mobility",
                                    "fit_min_active", "omega_common", "freq_spread_active", "ellipse_residual",
                                    "ellipse_repeatability", "distal_share_before", "distal_share_after",
                                    "track_err_rms", "track_err_max", "track_err_rel", "limit_violations",
                                    "torque_saturations", "aborted", "free_from", "release_angle_to_draw",
                                    "release_angle_to_displacement", "release_angle_to_force", "draw_displacement"};
  for (const std::string& j : active) names.push_back("closure:" + j);
  return names;
}

}  // namespace xstiff
