// Turns a StiffnessSpec into the plugin's parts for one model: the joints, the law, the
// reference configuration, and the checked K at the reference.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "stiffness/spring_force.h"
#include "stiffness/stiffness_law.h"

namespace xstiff {

struct BuiltStiffness {
  std::vector<ScalarJoint> joints;
  std::unique_ptr<StiffnessLaw> law;
  Eigen::VectorXd q_ref;   // (n) rad
  Eigen::MatrixXd K_ref;   // (n x n) K at q_ref
  Eigen::MatrixXd M_ref;   // (n x n)
  Eigen::MatrixXd G_ref;   // (n x n) gravity stiffness at q_ref
  std::vector<std::string> warnings;
  double omega_nominal = 0;  // rad/s the law's parameters set (LawEntry::omega_nominal): √λ, √k, else 0
};

// q_initial: the full qpos the scenario starts from (default for q_ref); qd_initial: the full
// qvel it starts with (empty = at rest), which only laws that look at the initial state use
// (uncoupled_twin, match energy). Throws InputError.
BuiltStiffness BuildStiffness(const mjModel* m, const StiffnessSpec& spec, const std::vector<double>& q_initial,
                              const std::vector<double>& qd_initial = {});

// The spring force of a built stiffness anchored at q_ref.
std::unique_ptr<SpringForce> MakeSpringForce(const mjModel* m, BuiltStiffness built);

}  // namespace xstiff
