#include "stiffness/passive_dispatch.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <shared_mutex>

namespace xstiff {
namespace {

thread_local const PassiveForceSet* t_bound = nullptr;
thread_local bool t_dispatching = false;
std::atomic<mjfGeneric> g_previous_callback{nullptr};
std::atomic<mjfAct> g_previous_act_dyn{nullptr};
std::mutex g_install_mutex;

// the attached sets; g_any_attached spares the CLI's bound threads the lock
std::shared_mutex g_attached_mutex;
std::vector<std::unique_ptr<PassiveForceSet>> g_attached;
std::atomic<bool> g_any_attached{false};

// clears the re-entry flag even when a callback throws (MuJoCo's error handler may)
struct DispatchGuard {
  DispatchGuard() { t_dispatching = true; }
  ~DispatchGuard() { t_dispatching = false; }
};

void ApplyAttached(const mjModel* m, mjData* d) {
  std::shared_lock lock(g_attached_mutex);
  for (const auto& set : g_attached) {
    if (set->Owns(m, d)) {
      set->Apply(m, d);
      return;
    }
  }
}

void DispatchPassive(const mjModel* m, mjData* d) {
  if (t_dispatching) return;  // a host callback that chains back to this one
  DispatchGuard guard;
  if (const mjfGeneric previous = g_previous_callback.load(std::memory_order_acquire)) previous(m, d);
  const PassiveForceSet* set = t_bound;
  if (set && set->Owns(m, d)) {
    set->Apply(m, d);
  } else if (g_any_attached.load(std::memory_order_acquire)) {
    ApplyAttached(m, d);
  }
}

// act_dot of a "user" actuator: the bound set's, else an attached set's, else the host's
// callback installed before, else 0 (MuJoCo's own behaviour without a callback)
mjtNum DispatchActDyn(const mjModel* m, const mjData* d, int actuator) {
  mjtNum act_dot = 0;
  const PassiveForceSet* set = t_bound;
  if (set && set->Owns(m, d) && set->ActDot(m, d, actuator, &act_dot)) return act_dot;
  if (g_any_attached.load(std::memory_order_acquire)) {
    std::shared_lock lock(g_attached_mutex);
    for (const auto& attached : g_attached) {
      if (attached->Owns(m, d)) {
        if (attached->ActDot(m, d, actuator, &act_dot)) return act_dot;
        break;
      }
    }
  }
  if (const mjfAct previous = g_previous_act_dyn.load(std::memory_order_acquire)) return previous(m, d, actuator);
  return 0;
}

}  // namespace

void InstallPassiveCallback() {
  std::lock_guard lock(g_install_mutex);
  if (mjcb_act_dyn != DispatchActDyn) {
    g_previous_act_dyn.store(mjcb_act_dyn, std::memory_order_release);
    mjcb_act_dyn = DispatchActDyn;
  }
  if (mjcb_passive == DispatchPassive) return;
  g_previous_callback.store(mjcb_passive, std::memory_order_release);
  mjcb_passive = DispatchPassive;
}

void AttachPassiveForces(std::unique_ptr<PassiveForceSet> set) {
  InstallPassiveCallback();
  std::unique_lock lock(g_attached_mutex);
  const auto same = std::find_if(g_attached.begin(), g_attached.end(),
                                 [&](const auto& s) { return s->Owns(set->model(), set->data()); });
  if (same != g_attached.end()) {
    *same = std::move(set);
  } else {
    g_attached.push_back(std::move(set));
  }
  g_any_attached.store(true, std::memory_order_release);
}

bool DetachPassiveForces(const mjModel* m, const mjData* d) {
  std::unique_lock lock(g_attached_mutex);
  const auto it = std::find_if(g_attached.begin(), g_attached.end(), [&](const auto& s) { return s->Owns(m, d); });
  if (it == g_attached.end()) return false;
  g_attached.erase(it);
  g_any_attached.store(!g_attached.empty(), std::memory_order_release);
  return true;
}

ScopedPassiveBinding::ScopedPassiveBinding(const PassiveForceSet& set) : previous_(t_bound) {
  // once per process: the bound threads of the CLI never race on mjcb_passive
  static std::once_flag once;
  std::call_once(once, InstallPassiveCallback);
  t_bound = &set;
}

ScopedPassiveBinding::~ScopedPassiveBinding() { t_bound = previous_; }

}  // namespace xstiff
