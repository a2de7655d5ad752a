// A model can carry its own default stiffness in MJCF <custom> fields, used when a scenario
// has no `stiffness:` section (the scenario always wins). The law is a text field; each of its
// parameters (the fields its struct lists, law_params.h) is xstiff_<key>:
//   <custom>
//     <text    name="xstiff_law"    data="scaled_inertia"/>   <!-- required: a registered law -->
//     <numeric name="xstiff_lambda" data="50"/>               <!-- a number: one value, 1/s² -->
//     <text    name="xstiff_mode"   data="configuration"/>    <!-- a choice: its name -->
//     <numeric name="xstiff_gravity_aware" data="1"/>         <!-- a flag: 0 | 1 -->
//     <numeric name="xstiff_k" size="2" data="50 50"/>        <!-- joint values: one or one per joint -->
//     <numeric name="xstiff_K" size="4" data="60 5 5 20"/>    <!-- a matrix: n² values, row by row -->
//     <text    name="xstiff_joints" data="joint1 joint2"/>    <!-- optional: the law's joints; default all -->
//     <numeric name="xstiff_q_ref" size="2" data="0 0"/>      <!-- optional: one per joint, rad; default initial q -->
//     <numeric name="xstiff_allow_indefinite" data="0"/>      <!-- optional flag (stiffness_spec.h) -->
//   </custom>
// Fields of other laws are ignored.
#pragma once

#include <mujoco/mujoco.h>

#include <optional>

#include "stiffness/stiffness_spec.h"

namespace xstiff {

// nullopt if the model has no xstiff_law text; InputError for an unknown law, a malformed
// field or a missing required one.
std::optional<StiffnessSpec> StiffnessFromModel(const mjModel* m);

}  // namespace xstiff
