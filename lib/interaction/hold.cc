// hold: a hand grabbing a joint where it is when the trigger fires,
//   τ_j = e(t)·(−k·(q_j − q_grab) − c·q̇_j)  for t ∈ [t_trigger, t_trigger + duration],
// e the grip envelope (tightening and loosening over `ramp`). Triggers: a time; the first zero
// crossing of the watched joint's displacement from equilibrium after `after`; the first peak
// of its speed |q̇| after `after` (a drop of 0.1 % below the maximum since the last trough,
// ≈ 14 ms late at √10 rad/s). §3.4 "holding the joint at the right time".
#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "interaction/interaction.h"
#include "model/model.h"

namespace xstiff {
namespace {

constexpr double kPeakDrop = 1e-3;    // relative drop below the maximum that marks a speed peak
constexpr double kMinRise = 0.01;     // rad/s a speed must rise from its trough to count as a peak

class Hold : public LiveHold {
 public:
  Hold(const mjModel* m, const HoldSpec& spec) : spec_(spec) {
    held_ = SelectJoints(m, {spec.joint})[0];
    watched_ = spec.trigger.event == TriggerEvent::kTime ? held_ : SelectJoints(m, {spec.trigger.joint})[0];
  }

  std::string Name() const override { return "hold " + spec_.joint; }

  // t1 = began + duration ≥ now + ramp: before now the grip is as it was (the envelope's
  // loosening term (t1 − t)/ramp ≥ 1), and a hold of this duration acts the same
  void LetGo(double now) override {
    if (std::isnan(began_) || let_go_) return;
    let_go_ = true;
    spec_.duration = std::max(now + spec_.ramp - began_, 2 * spec_.ramp);
  }
  bool gripping() const override { return !std::isnan(began_) && !let_go_; }
  HoldSpec spec() const override { return spec_; }

  void Apply(const InteractionContext& c, InteractionOutput& out) override {
    const double t = c.d->time;
    if (std::isnan(began_)) {
      if (!Triggered(c, t)) return;
      began_ = t;
      q_grab_ = c.d->qpos[held_.qpos_adr];
      std::ostringstream what;
      what << "grabs at q = " << q_grab_ << " rad (" << NameOf(kTriggerEventNames, spec_.trigger.event)
           << (spec_.trigger.event == TriggerEvent::kTime ? "" : " of " + spec_.trigger.joint) << ")";
      Log(out, t, what.str());
    }
    const double t1 = began_ + spec_.duration;
    if (t > t1) {
      if (std::isnan(ended_)) {
        ended_ = t1;
        Log(out, t1, "lets go");
      }
      return;
    }
    const double e = Envelope(t, began_, t1, spec_.ramp);
    out.tau[held_.dof_adr] +=
        e * (-spec_.stiffness * (c.d->qpos[held_.qpos_adr] - q_grab_) - spec_.damping * c.d->qvel[held_.dof_adr]);
  }

 private:
  bool Triggered(const InteractionContext& c, double t) {
    if (t < spec_.trigger.after) return false;
    if (spec_.trigger.event == TriggerEvent::kTime) return true;
    const double displacement = c.d->qpos[watched_.qpos_adr] - (*c.q_equilibrium)[watched_.dof_adr];
    const double speed = std::abs(c.d->qvel[watched_.dof_adr]);
    if (!armed_) {
      armed_ = true;
      last_displacement_ = displacement;
      speed_min_ = speed_max_ = speed;
      return false;
    }
    bool fire = false;
    if (spec_.trigger.event == TriggerEvent::kZeroCrossing) {
      fire = (displacement > 0) != (last_displacement_ > 0);
    } else {  // velocity_peak
      speed_max_ = std::max(speed_max_, speed);
      if (speed < speed_min_) speed_min_ = speed_max_ = speed;  // a new trough: the peak comes later
      fire = speed_max_ - speed_min_ > kMinRise && speed < (1 - kPeakDrop) * speed_max_;
    }
    last_displacement_ = displacement;
    return fire;
  }

  HoldSpec spec_;
  bool let_go_ = false;
  ScalarJoint held_, watched_;
  double q_grab_ = 0;  // rad
  bool armed_ = false;
  double last_displacement_ = 0, speed_min_ = 0, speed_max_ = 0;
};

}  // namespace

std::unique_ptr<Interaction> MakeHold(const mjModel* m, const HoldSpec& spec) { return std::make_unique<Hold>(m, spec); }

std::unique_ptr<LiveHold> MakeLiveHold(const mjModel* m, const HoldSpec& spec) { return std::make_unique<Hold>(m, spec); }

}  // namespace xstiff
