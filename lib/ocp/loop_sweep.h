// The singular-perturbation check of Eq. (11)-(12) (issue 29): a throw's optimal u replayed as
// the command θ̇_d of a finite motor velocity loop, τ = K_P(θ̇_d − θ̇), on motors of inertia B
// (Eq. 9), over a sweep of K_P; each replay compared with the ideal replay (θ̇ = u, the limit
// ε = K_P⁻¹ → 0) of the same optimum on the same MuJoCo model.
//
// Tikhonov's theorem: the loop's fast state θ̇ settles to u within a boundary layer of about
// B/K_P; outside it the slow states (θ, q, q̇) differ from the limit's by O(ε). So the end-effector
// speed's error should fall as ε¹; `loop_convergence_rate` measures the slope.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "ocp/elastic_dynamics.h"
#include "ocp/mujoco_replay.h"
#include "ocp/throw_problem.h"
#include "record/recording.h"
#include "scenario/scenario.h"

namespace xstiff {

// One K_P of the sweep.
struct LoopSweepPoint {
  double kp = 0;                 // N·m·s/rad, every motor
  double timestep = 0;           // s, the replay's (the scenario's split so the loop is resolved)
  double ee_speed = 0;           // m/s at T
  double speed_error = 0;        // |v − v_ideal| / v_ideal
  bool peak_order_same = false;  // the links' speed peaks come in the ideal replay's order
  bool proximo_distal = false;   // … and in chain order (strictly rising peak times)
  double peak_shift_max = 0;     // s, the largest shift of a link's peak time against the ideal
  double theta_lag_max = 0;      // rad, max |θ − (θ0 + ∫u)| over the run
  double tracking_rms = 0;       // rad/s, rms of θ̇ − θ̇_d over the run
  double tau_peak = 0;           // N·m, max |τ_i| over the run and the motors
  bool diverged = false;
};

struct LoopSweep {
  double ideal_speed = 0;        // m/s, the ideal replay's v_EE at T
  std::vector<double> ideal_peak_times;  // s, per link
  std::vector<LoopSweepPoint> points;    // in the order of the kp list
};

// The links' absolute angular speed ‖ω_i‖ peaks in a replay recording (link i: the body moved by
// joint i), re-evaluated from the q:, qd: columns on m; times in s, per joint.
std::vector<double> LinkSpeedPeakTimes(const mjModel* m, const std::vector<ScalarJoint>& joints, const Recording& rec);

// The ideal replay's speed at T and link peak times (the reference of every loop replay).
LoopSweep IdealReference(const Scenario& s, const ElasticJointModel& ocp_model, const ReplayOutcome& ideal);

// The readings of one loop replay `r` against the reference.
LoopSweepPoint MeasureLoopReplay(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                                 const LoopSweep& reference, double kp, double timestep, const ReplayOutcome& r);

// Replays traj through the loop at each kp (B from the scenario's motors:), and the ideal motors
// once. `ideal` is the ideal replay's outcome (ReplayThrow of the scenario without motors).
LoopSweep RunLoopSweep(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                       const ReplayOutcome& ideal, const std::vector<double>& kp_values);

// The sweep as a table (loop_sweep.csv): one row per K_P.
Recording LoopSweepTable(const LoopSweep& sweep);

// Summary metrics of a sweep (docs/metrics.md, "Motors"): loop_convergence_rate,
// loop_kp_speed_1pct, loop_tau_peak_1pct, loop_kp_sequence, loop_tau_peak_max_kp, loop_speed_error_max_kp.
std::map<std::string, double> LoopSweepMetrics(const LoopSweep& sweep);

}  // namespace xstiff
