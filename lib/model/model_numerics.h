// Per-joint values of a model: given in the scenario (one value, or one per dof), or else read
// from the model's own <custom><numeric name=...> data (the Panda's limits and gains live there).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <vector>

namespace xstiff {

// The model's <custom><numeric name=...> of length nv, or the given values (one or nv);
// InputError naming the key if neither exists.
Eigen::VectorXd PerJointValues(const mjModel* m, const std::vector<double>& given, const char* numeric,
                               const char* key);

}  // namespace xstiff
