// Metrics of a virtual-coupling run (definitions in docs/panda.md, "Metrics"), computed from
// its recording and a few facts the run knows (release time, push direction, hold times).
// Free window = samples with t ≥ free_from (after the last interaction let go).
//   ee_straightness   σ₂²/σ₁² of the end-effector path in the free window (0 = a line)
//   ee_planarity      σ₃²/σ₁² (0 = a plane)
//   ee_align_push     |u₁·d| with the push direction d
//   ee_align_mobility |u₁·m̂| with m = J_a M_a⁻¹ J_aᵀ d at the push's start configuration
//   fit_min_active, omega_common, freq_spread_active   velocity fits of the active joints
//   closure:<joint>   OrbitClosure of (q_i, q̇_i/ω) at P = 2π/ω_nominal, per active joint
//   ellipse_residual, ellipse_repeatability           FitPlanarEllipse; OrbitClosure of the ee path at P
//   distal_share_before|after  ⟨E_distal⟩/⟨Σ_i E_i⟩, E_i = ½M_ii q̇_i² + ½K_ii (q_i − q̂0_i)²,
//                     before = the period P before the hold, after = from the hold's end
//   track_err_rms|max|rel  q̇ − q̇_des over the active joints and the whole run
//   slingshot (a line guide: draw back, hold, let go; paper §3.1), with b = x(t_r + P/4) − x(t_r)
//   the first quarter period of free motion after the release t_r:
//     release_angle_to_draw          deg between b and −(the guide's offset direction)
//     release_angle_to_displacement  deg between b and −(x(t_r) − x(t_draw)), what the hand moved
//     release_angle_to_force         deg between b and −f̄, f̄ the hand's mean force over the hold
//     draw_displacement              |x(t_r) − x(t_draw)|, m
//   limit_violations, torque_saturations, aborted
#pragma once

#include <Eigen/Dense>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "record/recording.h"

namespace xstiff {

struct VirtualRunFacts {
  std::vector<std::string> active;          // active joints; the last one is "distal"
  Eigen::VectorXd q_hat0;                   // (n) rad
  Eigen::VectorXd M_diag, K_diag;           // (n) at q̂0: kg·m², N·m/rad
  double omega_nominal = 0;                 // rad/s
  double free_from = 0;                     // s
  std::optional<Eigen::Vector3d> push_direction, mobility_direction;
  std::optional<double> hold_begin, hold_end;  // s
  bool ellipse = false;                     // a guided ellipse happened
  // a line guide (the slingshot): its offset direction, when it began, when its hold began
  // (the draw ended) and when it let go
  std::optional<Eigen::Vector3d> draw_direction;
  double draw_begin = 0, hold_begin_line = 0, draw_release = 0;
  long limit_violations = 0;
  long torque_saturations = 0;
  bool aborted = false;
};

std::map<std::string, double> VirtualCouplingMetrics(const Recording& rec, const VirtualRunFacts& facts);

}  // namespace xstiff
