// Eq. (12) with a variable stiffness (issue 30), evaluated on MuJoCo for readings and replays
// (the transcription differentiates its tape, taped_acceleration.h):
//   x = [θ, q, q̇, s],  u = [θ̇, w],  f = [θ̇;  q̇;  M(q)⁻¹(−h − K(s)(q − θ));  w],  K(s) = Σ s_j K_j
// and the scenario's `optimal_control.vsa` as the problem's VsaOcp.
#pragma once

#include <optional>

#include <Eigen/Dense>

#include "ocp/elastic_dynamics.h"
#include "ocp/throw_problem.h"
#include "scenario/scenario.h"

namespace xstiff {

// xdot (3n + ns) for x (3n + ns), u (n + ns); model.K is only the point a is corrected from
void VsaDynamics(const ElasticJointModel& model, ElasticJointData& data, const VsaOcp& vsa, const double* x,
                 const double* u, double* xdot);

// the family K(s) = Σ s_j K_j the scenario's K belongs to (the loader checked it), s(0) its
// coordinates, the bounds of `vsa:`; none without `vsa:`. K: the scenario's constant stiffness
std::optional<VsaOcp> VsaOfScenario(const Scenario& s, const mjModel* m, const Eigen::MatrixXd& K);

}  // namespace xstiff
