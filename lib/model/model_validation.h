// What xstiff requires of a compiled model beyond what MuJoCo's compiler checks, so nothing
// downstream (stiffness laws, modes, metrics, figures) ever sees a model it cannot handle:
//   - every real number finite: MuJoCo's XML reader accepts "nan" and "inf", and a NaN body
//     position turns every site path and figure axis into NaN;
//   - at least one hinge or slide joint (the stiffness laws, modes and phase plots act on
//     them; nv = 0 would leave every matrix empty);
//   - no free or ball joint (a stiffness K(q) is defined on scalar joint angles only, and a
//     quaternion joint makes nq != nv).
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace xstiff {

// InputError "LABEL: site 'ee' has a non-finite position (site_pos[0] = nan) ..." for the first
// NaN or Inf among mjModel's real-valued arrays and options. LABEL names the model (its path).
void RequireFiniteModel(const mjModel* m, const std::string& label);

// InputError "LABEL: the model has no hinge or slide joint: ..." or "LABEL: joint 'j' is a
// ball joint: ...".
void RequireElasticJoints(const mjModel* m, const std::string& label);

}  // namespace xstiff
