#include "stiffness/passive_dispatch.h"

#include <mutex>

namespace xstiff {
namespace {

thread_local const PassiveForceSet* t_bound = nullptr;
mjfGeneric g_previous_callback = nullptr;

void DispatchPassive(const mjModel* m, mjData* d) {
  if (g_previous_callback) g_previous_callback(m, d);
  const PassiveForceSet* set = t_bound;
  if (set && set->Owns(m, d)) set->Apply(m, d);
}

}  // namespace

void InstallPassiveCallback() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mjcb_passive != DispatchPassive) g_previous_callback = mjcb_passive;
    mjcb_passive = DispatchPassive;
  });
}

ScopedPassiveBinding::ScopedPassiveBinding(const PassiveForceSet& set) : previous_(t_bound) {
  InstallPassiveCallback();
  t_bound = &set;
}

ScopedPassiveBinding::~ScopedPassiveBinding() { t_bound = previous_; }

}  // namespace xstiff
