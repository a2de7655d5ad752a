// MuJoCo 2.2.2 has one process-wide mjcb_passive and no user-data argument, so xstiff installs
// one callback that dispatches to the force set bound to the calling thread. Binding is a
// thread-local pointer set around mj_step / mj_forward (ScopedPassiveBinding): no map look-up,
// no lock, no allocation in the callback, and several models with different laws can step in
// several threads at once. A set only acts on the (model, data) it was built for; for any
// other model or data the callback adds nothing (STYLE.md: do nothing for a model that lacks
// its parameters).
// A host program that calls mj_step itself (the installed plugin, <xstiff/stiffness.h>) cannot
// bind: it attaches a set instead (AttachPassiveForces), which acts in whichever thread steps
// that data. The callback looks attached sets up only when some are attached, under a shared
// lock (no allocation), after the thread's binding.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

namespace xstiff {

// A generalized force that is a function of the current stage's state. Add() runs at every
// integrator stage and inside finite differences: it must only *add* into d->qfrc_passive.
class PassiveForce {
 public:
  virtual ~PassiveForce() = default;
  virtual void Add(const mjModel* m, mjData* d) = 0;
  // The activation derivative of an actuator with dyntype "user" this force owns (MuJoCo's
  // mjcb_act_dyn, called after mj_passive in every stage): false if it is not this force's.
  virtual bool ActDot(const mjModel*, const mjData*, int /*actuator*/, mjtNum* /*act_dot*/) const { return false; }
};

// The passive forces of one (model, data) pair.
class PassiveForceSet {
 public:
  PassiveForceSet(const mjModel* m, const mjData* d) : m_(m), d_(d) {}
  void Push(std::unique_ptr<PassiveForce> force) { forces_.push_back(std::move(force)); }
  bool Owns(const mjModel* m, const mjData* d) const { return m == m_ && d == d_; }
  const mjModel* model() const { return m_; }
  const mjData* data() const { return d_; }
  void Apply(const mjModel* m, mjData* d) const {
    for (const auto& force : forces_) force->Add(m, d);
  }
  bool ActDot(const mjModel* m, const mjData* d, int actuator, mjtNum* act_dot) const {
    for (const auto& force : forces_) {
      if (force->ActDot(m, d, actuator, act_dot)) return true;
    }
    return false;
  }
  bool empty() const { return forces_.empty(); }

 private:
  const mjModel* m_;
  const mjData* d_;
  std::vector<std::unique_ptr<PassiveForce>> forces_;
};

// Installs the dispatching mjcb_passive, and the dispatching mjcb_act_dyn for the motor side's
// "user" activations (motor_side.h), which asks the same bound or attached set (idempotent, thread-safe). A callback installed before
// is kept and called first. If the host replaced xstiff's callback since, the next call installs
// it again and chains to the host's; a host callback that itself chains back to xstiff's is not
// run twice (the callback ignores re-entry on its own thread).
void InstallPassiveCallback();

// Attaches the set to its (model, data) for every thread, until detached; replaces a set
// attached before to the same pair. Installs the callback. Not while that data is stepping.
void AttachPassiveForces(std::unique_ptr<PassiveForceSet> set);

// Removes the set attached to (m, d); false if there was none.
bool DetachPassiveForces(const mjModel* m, const mjData* d);

// Binds a force set to the current thread for the guard's lifetime; nests.
class ScopedPassiveBinding {
 public:
  explicit ScopedPassiveBinding(const PassiveForceSet& set);
  ~ScopedPassiveBinding();
  ScopedPassiveBinding(const ScopedPassiveBinding&) = delete;
  ScopedPassiveBinding& operator=(const ScopedPassiveBinding&) = delete;

 private:
  const PassiveForceSet* previous_;
};

}  // namespace xstiff
