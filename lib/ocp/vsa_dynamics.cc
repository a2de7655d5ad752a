#include "ocp/vsa_dynamics.h"

#include "dynamics/rigid_body.h"
#include "stiffness/stiffness_builder.h"
#include "stiffness/vsa_family.h"

namespace xstiff {

void VsaDynamics(const ElasticJointModel& model, ElasticJointData& data, const VsaOcp& vsa, const double* x,
                 const double* u, double* xdot) {
  const int n = model.n, ns = vsa.ns();
  // a with model.K, then M⁻¹(K − K(s))(q − θ): the same Eq. (12) at K(s)
  Dynamics(model, data, x, u, xdot);
  const Eigen::Map<const Eigen::VectorXd> theta(x, n), q(x + n, n);
  const Eigen::MatrixXd M = MassMatrix(model.m, data.d.get(), q);
  const Eigen::VectorXd correction = M.llt().solve((model.K - vsa.K(x + 3 * n)) * (q - theta));
  for (int i = 0; i < n; ++i) xdot[2 * n + i] += correction[i];
  for (int j = 0; j < ns; ++j) xdot[3 * n + j] = u[n + j];  // ṡ = w
}

std::optional<VsaOcp> VsaOfScenario(const Scenario& s, const mjModel* m, const Eigen::MatrixXd& K) {
  const OptimalControlSpec* spec = s.optimal_control();
  if (!spec || !spec->vsa) return std::nullopt;
  const VsaFamily family = MakeVsaFamily(spec->vsa->kind, BuildStiffness(m, s.stiffness, s.initial.q).M_ref, K);
  VsaOcp v;
  v.basis = family.basis;
  v.s0 = family.s0;
  v.s_min = Eigen::VectorXd::Constant(family.s0.size(), spec->vsa->min);
  v.s_max = Eigen::VectorXd::Constant(family.s0.size(), spec->vsa->max);
  v.w_max = spec->vsa->w_max;
  return v;
}

}  // namespace xstiff
