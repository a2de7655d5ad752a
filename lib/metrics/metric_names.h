// The names of the metrics each kind of run reports, for checking `expect:`, `metrics:` and
// `report:` at load time. The values are computed where the run is: ComputeMetrics
// (run_metrics.h) for every run, the throw metrics in ocp/throw_metrics.cc, the virtual-coupling
// metrics in virtual/virtual_metrics.cc. docs/metrics.md defines them.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

// Every run: the single-frequency fit, spread, directedness, closure and drift.
std::vector<std::string> MetricNames(const std::vector<std::string>& joints);

// An optimal-control run (Eq. 8-14): solver, throw speed, replay, switches, E_cross.
std::vector<std::string> ThrowMetricNames(const std::vector<std::string>& joints);
// ... and with torque-controlled motors (Eq. 8-9) also: the replay's peak |τ| and |θ̇|
std::vector<std::string> MotorThrowMetricNames();
// a throw with a variable stiffness (optimal_control.vsa, ocp/stiffness_power.h)
std::vector<std::string> VsaThrowMetricNames();
// a throw with optimal_control.refine: ee_speed_coarse, the N-grid optimum's speed (m/s)
std::vector<std::string> RefineMetricNames();

// A throw whose motors have a velocity loop (`motors:`, Eq. 9 and 11; ocp/loop_sweep.h): its
// readings against the ideal replay, and with `loop_sweep` the sweep's summary.
std::vector<std::string> MotorLoopMetricNames(bool loop_sweep);

// A free run with a motor side (`motors:`, Eq. 9): the predicted 2n modes (dynamics/motor_modes.h).
std::vector<std::string> MotorModeMetricNames();

// A virtual-coupling run (Eq. 6-7) with these active joints: path shape, tracking, limits.
std::vector<std::string> VirtualCouplingMetricNames(const std::vector<std::string>& active);

}  // namespace xstiff
