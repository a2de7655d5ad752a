// Watches MuJoCo's constraint forces step by step and keeps, per source (a joint's limit, a
// contact pair, ...), how often and how hard it acted (record/constraint_activity.h). A spring's
// free oscillation is the motion only while nothing else pushes: a limit reached, a contact or
// an equality dragging a joint along all change the result and are listed in metrics.json.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "record/constraint_activity.h"

namespace xstiff {

class ConstraintLog {
 public:
  // after a step (or mj_forward): the constraint rows d->efc_* of that evaluation, at time t
  void Observe(const mjModel* m, const mjData* d, double t);

  // every source that acted, sorted by kind then name
  std::vector<ConstraintActivity> Activity() const;

  // "joint limit 'elbow' (peak 3.2), contact 'hand/floor' (peak 41)": the sources that acted
  // within `window` s before t; "" when none did
  std::string ActingNear(double t, double window) const;

 private:
  std::map<std::pair<std::string, std::string>, ConstraintActivity> sources_;
};

// One line per source that hit something (IsHit), for a run's warnings; "" when none did.
std::string ConstraintWarning(const std::vector<ConstraintActivity>& activity);

}  // namespace xstiff
