// A model can carry its own default stiffness in MJCF <custom> fields, used when a scenario
// has no `stiffness:` section (the scenario always wins):
//   <custom>
//     <text    name="xstiff_law"    data="scaled_inertia"/>   <!-- required: a registered law -->
//     <numeric name="xstiff_lambda" data="50"/>               <!-- scaled_inertia, 1/s² -->
//     <text    name="xstiff_mode"   data="configuration"/>    <!-- scaled_inertia: fixed | configuration -->
//     <numeric name="xstiff_gravity_aware" data="1"/>         <!-- scaled_inertia, 0 | 1 -->
//     <numeric name="xstiff_k" size="2" data="50 50"/>        <!-- diagonal, N·m/rad -->
//   </custom>
#pragma once

#include <mujoco/mujoco.h>

#include <optional>

#include "stiffness/stiffness_spec.h"

namespace xstiff {

// nullopt if the model has no xstiff_law text; InputError for a malformed field.
std::optional<StiffnessSpec> StiffnessFromModel(const mjModel* m);

}  // namespace xstiff
