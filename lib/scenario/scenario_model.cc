#include "scenario/scenario_model.h"

#include "common/errors.h"

namespace xstiff {

ModelPtr PrepareModel(const Scenario& s) {
  ModelPtr m = LoadModel(s.model);
  m->opt.timestep = s.timestep;
  switch (s.integrator) {
    case Integrator::kEuler: m->opt.integrator = mjINT_EULER; break;
    case Integrator::kRK4: m->opt.integrator = mjINT_RK4; break;
    case Integrator::kImplicit: m->opt.integrator = mjINT_IMPLICIT; break;
  }
  if (!s.gravity) mju_zero3(m->opt.gravity);
  ApplyDamping(m.get(), s.damping);
  return m;
}

void ApplyDamping(mjModel* m, const std::vector<double>& damping) {
  if (damping.empty()) return;
  const std::vector<ScalarJoint> joints = ScalarJoints(m);
  // the loader checked the count at the damping key (variant_parser.cc)
  if (damping.size() != 1 && damping.size() != joints.size()) {
    throw InputError("damping: expected one value or one per joint (" + std::to_string(joints.size()) + ")");
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    m->dof_damping[joints[i].dof_adr] = damping.size() == 1 ? damping[0] : damping[i];
  }
}

}  // namespace xstiff
