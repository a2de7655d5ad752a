// A virtual-coupling run (paper §3): the Panda in MuJoCo behind its emulated joint-velocity
// interface (lib/robot), the virtual system of Eq. (6)-(7) computing q̇_des from the measured
// τ_ext (lib/virtual), and the virtual human (lib/interaction). The scenario's `stiffness:` is
// the virtual system's K on its `joints` (the active joints); it is NOT applied to the robot
// as a passive spring: this run builds its own MuJoCo model and data, no mjcb_passive.
//
// Per 1 kHz tick, at the state after mj_step1 (positions, velocities, M(q), Jacobians valid):
//   τ_int = Σ interactions (Jᵀ·F, joint holds)   → τ_ext = estimate(τ_int)   (filter, noise)
//   virtual step with M_a(q), τ_ext,a             → q̇_des (active; others 0 = hold still)
//   velocity interface: filter, limits, torque    → qfrc_applied = τ_ctrl + τ_int;  mj_step2
// mj_step1/mj_step2 integrate with Euler (RK4 is not available with a split step), which is
// what a 1 kHz discrete controller sees anyway.
#pragma once

#include "scenario/scenario.h"
#include "record/run_result.h"

namespace xstiff {

// Columns: the core ones (RecordingColumns) then qhat:<a>, qhatd:<a> (active joints),
// qd_des:<j>, tau_ext:<j> (all joints), f_ext:x|y|z. Events are logged as warnings
// "event t = … s: …"; the metrics of virtual_metrics.h come back in extra_metrics.
RunResult RunVirtualCoupling(const Scenario& s);

}  // namespace xstiff
