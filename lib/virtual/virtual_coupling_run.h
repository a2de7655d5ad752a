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

#include <memory>

#include "interaction/interaction.h"
#include "model/model.h"
#include "record/run_result.h"
#include "scenario/scenario.h"

namespace xstiff {

// The run above, one step at a time: `run` loops Step() to the end; `xstiff view` steps it to
// the wall clock and adds the live hand. Same code, same bytes.
class VirtualCouplingLoop {
 public:
  // open_ended: no end at s.duration (the viewer); Finish() ends it at the current step, as a
  // run of duration step_index()·timestep ends.
  explicit VirtualCouplingLoop(const Scenario& s, bool open_ended = false);
  ~VirtualCouplingLoop();
  // an interaction besides the scenario's, after those added before it in the tick; one added
  // later than the start must do nothing before it is added (a hold triggered at that time)
  void AddInteraction(std::unique_ptr<Interaction> interaction);
  // One timestep; false once the run has ended (its duration, an abort, a divergence).
  bool Step();
  // The run's result: recording, warnings, metrics. Call once. added: the specs of the added
  // interactions, in order, as a scripted run of the same would list them (its metrics read
  // holds and guides from them).
  RunResult Finish(const std::vector<InteractionSpec>& added = {});

  const mjModel* model() const;
  const mjData* data() const;  // after a Step: the state after mj_step2
  const Scenario& scenario() const;
  long step_index() const;  // k: the pass the next Step runs
  bool ended() const;
  const std::string& end_reason() const;  // why it ended early (abort, divergence); "" otherwise
  const Recording& recording() const;
  const std::vector<ScalarJoint>& active_joints() const;
  const Eigen::VectorXd& q_hat0() const;  // (n) rad

 private:
  struct State;
  bool Pass(bool last);
  std::unique_ptr<State> st_;
};

// Columns: the core ones (RecordingColumns) then qhat:<a>, qhatd:<a> (active joints),
// qd_des:<j>, tau_ext:<j> (all joints), f_ext:x|y|z. Events are logged as warnings
// "event t = … s: …"; the metrics of virtual_metrics.h come back in extra_metrics.
RunResult RunVirtualCoupling(const Scenario& s);

}  // namespace xstiff
