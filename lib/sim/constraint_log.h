// Watches MuJoCo's constraint forces step by step and keeps, per source (a joint's limit, a
// contact pair, ...), how often and how hard it acted (record/constraint_activity.h). A spring's
// free oscillation is the motion only while nothing else pushes: a limit reached, a contact or
// an equality dragging a joint along all change the result and are listed in metrics.json.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <mujoco/mujoco.h>

#include "record/constraint_activity.h"

namespace xstiff {

class ConstraintLog {
 public:
  // after a step (or mj_forward): the constraint rows d->efc_* of that evaluation, at time t.
  // Per step it only sums forces by integer ids; names are made when the log is read.
  void Observe(const mjData* d, double t);

  // every source that acted, sorted by kind then name
  std::vector<ConstraintActivity> Activity(const mjModel* m) const;

  // `reason` followed by "; constraints acting just before: joint limit 'elbow' (peak force 3.2), …",
  // the sources that acted within `window` s before t; `reason` alone when none did
  std::string WithActingBefore(const mjModel* m, const std::string& reason, double t, double window) const;

 private:
  struct Tally {
    long steps = 0;
    double first_time = 0, last_time = 0, peak_force = 0;
  };
  // (mjtConstraint group, object id, second id: a contact's second geom, else -1)
  using Source = std::tuple<int, int, int>;
  std::map<Source, Tally> sources_;
};

// One line per source that hit something (IsHit), for a run's warnings; "" when none did.
std::string ConstraintWarning(const std::vector<ConstraintActivity>& activity);

}  // namespace xstiff
