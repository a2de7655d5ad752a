#include "stiffness/stiffness_builder.h"

#include "common/errors.h"
#include "dynamics/rigid_body.h"
#include "stiffness/law_registry.h"
#include "stiffness/stiffness_check.h"

namespace xstiff {

BuiltStiffness BuildStiffness(const mjModel* m, const StiffnessSpec& spec, const std::vector<double>& q_initial,
                              const std::vector<double>& qd_initial) {
  const LawEntry* entry = FindLaw(spec.law);
  if (!entry) throw InputError("law: unknown stiffness law '" + spec.law + "', expected " + LawNames());

  BuiltStiffness built;
  built.joints = spec.joints.empty() ? ScalarJoints(m) : SelectJoints(m, spec.joints);
  const int n = static_cast<int>(built.joints.size());
  // the loader refuses such a model (model_validation.h); a library caller gets the same answer
  if (n == 0) throw InputError("the model has no hinge or slide joint: a stiffness law needs at least one");

  Eigen::VectorXd q_full = Eigen::Map<const Eigen::VectorXd>(q_initial.data(), m->nq);
  if (!spec.q_ref.empty()) {
    if (static_cast<int>(spec.q_ref.size()) != n) {
      throw InputError("q_ref: expected " + std::to_string(n) + " values, got " + std::to_string(spec.q_ref.size()));
    }
    for (int i = 0; i < n; ++i) q_full[built.joints[i].qpos_adr] = spec.q_ref[i];
  }
  built.q_ref.resize(n);
  for (int i = 0; i < n; ++i) built.q_ref[i] = q_full[built.joints[i].qpos_adr];

  // M and G at the reference, restricted to the law's joints
  DataPtr scratch = MakeData(m);
  const Eigen::MatrixXd M_full = MassMatrix(m, scratch.get(), q_full);
  const Eigen::MatrixXd G_full = GravityStiffness(m, scratch.get(), q_full);
  built.M_ref.resize(n, n);
  built.G_ref.resize(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      built.M_ref(r, c) = M_full(built.joints[r].dof_adr, built.joints[c].dof_adr);
      built.G_ref(r, c) = G_full(built.joints[r].dof_adr, built.joints[c].dof_adr);
    }
  }

  // the initial state on the law's joints: deflection from q_ref and velocity
  XSTIFF_CHECK(qd_initial.empty() || static_cast<int>(qd_initial.size()) == m->nv);
  Eigen::VectorXd d_initial(n), qd_on_joints = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    d_initial[i] = q_initial[built.joints[i].qpos_adr] - built.q_ref[i];
    if (!qd_initial.empty()) qd_on_joints[i] = qd_initial[built.joints[i].dof_adr];
  }

  LawContext ctx{m, n, built.q_ref, built.M_ref, built.G_ref, d_initial, qd_on_joints};
  built.law = entry->make(spec, ctx);
  built.K_ref.setZero(n, n);
  built.law->Evaluate({built.q_ref, built.M_ref}, built.K_ref);
  if (spec.law != "none") built.warnings = CheckStiffness(built.K_ref, built.G_ref, spec.allow_indefinite);

  built.omega_nominal = entry->omega_nominal(spec);
  return built;
}

std::unique_ptr<SpringForce> MakeSpringForce(const mjModel* m, BuiltStiffness built) {
  SpringAnchor anchor{built.q_ref, {}};
  return std::make_unique<SpringForce>(m, std::move(built.joints), std::move(built.law), std::move(anchor));
}

}  // namespace xstiff
