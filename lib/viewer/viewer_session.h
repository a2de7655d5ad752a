// What `xstiff view` does, without a window: the scenario's variants, the run in progress (a
// VirtualCouplingLoop, open-ended) with the live hand in it, physics stepped to the wall clock
// and the trials it records. The window (viewer_window.h) draws it and feeds it input; a test
// can drive it directly.
//
// Real time: Advance(w) steps the physics until its time has moved by w·speed (speed 1, or
// kSlowMotion), at the run's own timestep, but stops stepping after kStepBudget seconds of wall
// time in one call; what is left is owed and stepped by the next calls (owes(): the window skips
// drawing meanwhile). Only what is owed beyond kMaxLag of the clock is dropped: the session is
// then behind, and pace() says whether physics or drawing is the cause (viewer_pace.h).
//
// Trials: a trial runs from the start, a reset or a variant switch to the next reset, switch or
// the end. With a record folder each trial is written as a run of `run` is (output/
// variant_outputs.h): DIR/<scenario>/<variant>-trial<N>/{timeseries.csv, metrics.json,
// scenario.yaml} and hand.csv, the hand's replay file; scenario.yaml names it relative to its
// own folder, `interactions: - replay: {file: hand.csv}`, so `xstiff run …/scenario.yaml`
// replays the trial wherever the folder was moved. A trial carries no expectations (the
// variant's are about its scripted push over its whole duration).
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"
#include "viewer/live_hand.h"
#include "viewer/viewer_pace.h"
#include "virtual/virtual_coupling_run.h"

namespace xstiff {

inline constexpr double kSlowMotion = 0.1;   // speed of slow motion
inline constexpr double kStepBudget = 0.05;  // s of wall time one Advance may spend stepping
inline constexpr double kOpenHold = 1e9;     // s: a hold's duration until the person lets go

class ViewerSession {
 public:
  // variants: the runs of one scenario file (virtual coupling; InputError otherwise); start:
  // the index of the first to run; record_dir: "" = trials are not written.
  ViewerSession(std::vector<Scenario> variants, size_t start, std::string record_dir);

  // Steps the physics by wall_seconds of the clock (see above). before_step(t) runs before
  // each step with session_time() (scripted input goes in there; it may reset or switch).
  void Advance(double wall_seconds, const std::function<void(double)>& before_step = {});
  void StepOnce();  // one timestep, paused or not

  void TogglePause() { paused_ = !paused_; }
  void ToggleSlowMotion() { speed_ = speed_ == 1 ? kSlowMotion : 1; }
  // Ends the trial; starts the same variant from its initial state.
  void Reset();
  // Ends the trial; starts variant `index` from the current pose, at rest and in equilibrium
  // there (q̂0 = the pose), without the scenario's scripted interactions: push it again.
  void SwitchVariant(size_t index);
  void NextVariant() { SwitchVariant((current_ + 1) % variants_.size()); }
  // Grabs the joint that moves `body` (its first hinge or slide) where it is, as the hold of
  // Figs. 7-8 does (interaction/hold.cc, its default grip), from the next tick; or, while one
  // is held, lets go of it (the grip loosens over its ramp).
  void ToggleHold(int body);
  std::string held_joint() const;  // "" when none is held
  // Ends the trial (written when recording); the session is over.
  void Finish();

  LiveHand& hand() { return *hand_; }
  const VirtualCouplingLoop& loop() const { return *loop_; }
  const Scenario& variant() const { return variants_[current_]; }
  const std::vector<Scenario>& variants() const { return variants_; }
  size_t variant_index() const { return current_; }
  long runs() const { return runs_; }  // runs started so far: a reset or switch adds one
  bool paused() const { return paused_; }
  double speed() const { return speed_; }
  // simulated time was dropped in the last second, or stepping alone cannot keep up
  bool behind() const { return pace_.dropped() || pace_.limit(speed_) == PaceLimit::kPhysics; }
  // physics owes simulated time it has not stepped yet: the window draws less often meanwhile
  bool owes() const { return !paused_ && !loop_->ended() && owed_ >= loop_->scenario().timestep; }
  double real_time_factor() const { return pace_.real_time_factor(); }  // last second; NaN before
  const ViewerPace& pace() const { return pace_; }
  void Drew(double seconds) { pace_.AddDraw(seconds); }  // the window drew a frame in that long
  void Skipped() { pace_.AddSkip(); }                    // the window skipped a frame (owes())
  // simulated seconds stepped since the session began, over every trial (the script's clock;
  // after a run ended early, an abort or a divergence, it runs on with the wall clock)
  double session_time() const { return session_time_; }
  // the folders of the trials written so far
  const std::vector<std::string>& written() const { return written_; }
  // trials that could not be written as a run (why), e.g. shorter than a scripted push's start
  const std::vector<std::string>& not_written() const { return not_written_; }

 private:
  void Start(const Scenario& s);
  void EndTrial();

  std::vector<Scenario> variants_;
  size_t current_ = 0;
  std::string record_dir_;
  std::unique_ptr<VirtualCouplingLoop> loop_;
  LiveHand* hand_ = nullptr;  // owned by loop_
  std::vector<LiveHold*> holds_;  // owned by loop_, in the order they were added
  bool paused_ = false, finished_ = false;
  double speed_ = 1;
  double session_time_ = 0;
  double owed_ = 0;  // s of simulated time the clock asked for and no step has taken yet
  int trial_ = 0;
  long runs_ = 0;
  ViewerPace pace_;  // the last second's wall, simulated, stepping and drawing seconds
  std::vector<std::string> written_, not_written_;
};

}  // namespace xstiff
