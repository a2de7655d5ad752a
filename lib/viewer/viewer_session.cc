#include "viewer/viewer_session.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "common/errors.h"
#include "output/completion_marker.h"
#include "output/output_layout.h"
#include "output/variant_outputs.h"
#include "record/atomic_file.h"
#include "run/variant_outcome.h"
#include "scenario/replay_file.h"

namespace xstiff {
namespace fs = std::filesystem;

ViewerSession::ViewerSession(std::vector<Scenario> variants, size_t start, std::string record_dir)
    : variants_(std::move(variants)), current_(start), record_dir_(std::move(record_dir)) {
  XSTIFF_CHECK(start < variants_.size());
  for (const Scenario& s : variants_) {
    if (!s.virtual_coupling()) {
      throw InputError(s.source_file + ": variant " + s.variant +
                       ": xstiff view runs virtual-coupling scenarios (a `virtual:` section, the Panda); "
                       "for the other run kinds use `xstiff run FILE --render`");
    }
  }
  Start(variants_[current_]);
}

void ViewerSession::Start(const Scenario& s) {
  loop_ = std::make_unique<VirtualCouplingLoop>(s, /*open_ended=*/true);
  ++runs_;
  auto hand = std::make_unique<LiveHand>();
  hand_ = hand.get();
  loop_->AddInteraction(std::move(hand));
  holds_.clear();
}

void ViewerSession::ToggleHold(int body) {
  for (LiveHold* hold : holds_) {
    if (hold->gripping()) {
      hold->LetGo(loop_->data()->time);
      return;
    }
    if (std::isnan(hold->began())) return;  // paused before it grabbed: it grabs at the next tick
  }
  const mjModel* m = loop_->model();
  if (body <= 0 || body >= m->nbody || m->body_jntnum[body] < 1) return;
  const int joint = m->body_jntadr[body];
  const char* name = mj_id2name(m, mjOBJ_JOINT, joint);
  if (!name || (m->jnt_type[joint] != mjJNT_HINGE && m->jnt_type[joint] != mjJNT_SLIDE)) return;
  // a hold of the fig. 7-8 experiment (its default grip), triggered at the next tick
  HoldSpec spec;
  spec.joint = name;
  spec.trigger.event = TriggerEvent::kTime;
  spec.trigger.after = loop_->data()->time;
  spec.duration = kOpenHold;
  auto hold = MakeLiveHold(m, spec);
  holds_.push_back(hold.get());
  loop_->AddInteraction(std::move(hold));
}

std::string ViewerSession::held_joint() const {
  for (const LiveHold* hold : holds_) {
    if (hold->gripping()) return hold->spec().joint;
  }
  return "";
}

void ViewerSession::StepOnce() {
  if (loop_->ended()) return;
  loop_->Step();
  session_time_ += loop_->scenario().timestep;
}

void ViewerSession::Advance(double wall_seconds, const std::function<void(double)>& before_step) {
  using Clock = std::chrono::steady_clock;
  const auto begin = Clock::now();
  double simulated = 0, dropped = 0;
  double physics = 0;  // s of wall time in the steps alone: not the input run before them (a
                       // scripted screenshot draws), so "physics" is never charged with drawing
  if (!paused_ && loop_->ended()) {
    session_time_ += wall_seconds * speed_;  // nothing steps, the script's clock runs on
  } else if (!paused_) {
    // whole steps of the wall time times the speed; the rest is owed to the next calls
    owed_ += wall_seconds * speed_;
    if (owed_ > kMaxLag * speed_) {
      // caught up on later, it would show the robot further and further behind the hand: dropped
      dropped = owed_ - kMaxLag * speed_;
      owed_ = kMaxLag * speed_;
    }
    while (!paused_ && !loop_->ended()) {
      const double timestep = loop_->scenario().timestep;  // a switch may change it
      if (owed_ < timestep) break;
      if (std::chrono::duration<double>(Clock::now() - begin).count() > kStepBudget) break;
      if (before_step) before_step(session_time_);
      if (paused_ || loop_->ended()) break;  // the input just paused it, or the run is over
      const auto step = Clock::now();
      StepOnce();
      physics += std::chrono::duration<double>(Clock::now() - step).count();
      owed_ -= timestep;
      simulated += timestep;
    }
    if (paused_ || loop_->ended()) owed_ = 0;
  }
  pace_.AddAdvance(wall_seconds, simulated, physics, dropped);
}

void ViewerSession::Reset() {
  EndTrial();
  Start(variants_[current_]);
}

void ViewerSession::SwitchVariant(size_t index) {
  XSTIFF_CHECK(index < variants_.size());
  Scenario next = variants_[index];
  const mjModel* m = loop_->model();
  if (next.initial.q.size() != static_cast<size_t>(m->nq)) return;  // another model: no pose to keep
  // the pose now, at rest, as the new run's start and equilibrium (q̂0 = q(0)): a spring let go
  // far from its rest would start the robot with a jump the interface aborts on
  const mjData* d = loop_->data();
  next.initial.q.assign(d->qpos, d->qpos + m->nq);
  std::fill(next.initial.qd.begin(), next.initial.qd.end(), 0.0);  // a virtual-coupling run starts at rest
  next.stiffness.q_ref.clear();
  std::get<VirtualCouplingSpec>(next.kind).interactions.clear();   // the hand is the person's now
  EndTrial();
  variants_[index] = next;  // a reset of it starts here again
  current_ = index;
  Start(next);
}

void ViewerSession::Finish() {
  if (finished_) return;
  EndTrial();
  finished_ = true;
}

// The trial as a run of `run`: its scenario (the variant cut to the trial's length, the hand
// as a replay), its outcome through the code `run` uses, written in the layout `run` uses.
void ViewerSession::EndTrial() {
  const long k = loop_->step_index();
  const std::vector<ReplayRow> rows = hand_->rows();
  if (record_dir_.empty() || k < 1) {
    loop_.reset();
    return;
  }
  Scenario trial = loop_->scenario();
  const std::string base = trial.variant;
  const OutputLayout layout(record_dir_);
  VariantFolder folder("");
  do {
    trial.variant = base + "-trial" + std::to_string(++trial_);
    folder = layout.VariantDir(trial);
  } while (fs::exists(folder.dir()));
  fs::create_directories(folder.dir());
  // hand.csv beside scenario.yaml, which names it relative to its own folder (replay_file.h
  // ReplayFileName): the trial folder can be moved and still replays
  const std::string hand_file = (fs::path(folder.dir()) / ReplayFileName(0)).string();
  WriteFileAtomic(hand_file, ReplayFileText(rows));
  // the person's interactions as a scripted run lists them: the hand's replay, then the holds
  std::vector<InteractionSpec> added = {ReplaySpec{hand_file, rows}};
  for (const LiveHold* hold : holds_) added.push_back(hold->spec());
  RunResult run = loop_->Finish(added);
  loop_.reset();
  // the run of this duration ends where the trial did: at pass k, or, for a divergence (found
  // after the pass's mj_step2, which a run's last pass skips), one pass later
  trial.duration = (k + (run.diverged() ? 1 : 0)) * trial.timestep;
  if (trial.metrics.skip >= trial.duration) trial.metrics.skip = 0;  // a trial shorter than the skip
  // the variant's expectations are about its scripted push over its whole duration, not about
  // what a person did for a while: a trial carries none, and its replay judges nothing
  trial.expect.clear();
  auto& interactions = std::get<VirtualCouplingSpec>(trial.kind).interactions;
  interactions.insert(interactions.end(), added.begin(), added.end());
  // the trial as `run` will see it: its scenario.yaml loaded back (its expectations are then
  // defined there, file:line, as in the replay's metrics.json)
  const std::string scenario_file = (fs::path(folder.dir()) / "scenario.yaml").string();
  WriteFileAtomic(scenario_file, ResolvedScenarioYaml(trial));
  try {
    const Scenario loaded = LoadScenarioFile(scenario_file).variants.at(0);
    WriteVariantOutputs(folder, OutcomeOfRun(loaded, std::move(run)));
    WriteCompletionMarker(folder);  // complete as a run's folder is (output/completion_marker.h)
    written_.push_back(folder.dir());
  } catch (const InputError& e) {
    // e.g. a trial that ended before a scripted push began: no run of its length has it
    not_written_.push_back(folder.dir() + ": " + e.what());
  }
}

}  // namespace xstiff
