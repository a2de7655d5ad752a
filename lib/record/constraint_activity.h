// What MuJoCo's constraints did during a run, per source: a joint's or tendon's limit, an
// equality, a contact pair, a dof's friction loss. A free run is the springs' motion only while
// none of them acts; metrics.json "constraints" lists every one that did (sim/constraint_log.h).
#pragma once

#include <string>
#include <vector>

namespace xstiff {

struct ConstraintActivity {
  std::string kind;  // "joint_limit", "tendon_limit", "equality", "contact", "dof_friction", "tendon_friction"
  std::string name;  // the joint, tendon or equality; "geom1/geom2" for a contact
  long steps = 0;            // steps at whose end the constraint carried a non-zero force
  double first_time = 0;     // s, the first such step's end
  double last_time = 0;      // s, the last one's
  double peak_force = 0;     // the largest |force| summed over the source's constraint rows (N or N·m)
};

// A limit or a contact: the motion hit something (an equality or friction loss is part of the
// model's structure, a limit is not)
inline bool IsHit(const ConstraintActivity& a) {
  return a.kind == "joint_limit" || a.kind == "tendon_limit" || a.kind == "contact";
}

}  // namespace xstiff
