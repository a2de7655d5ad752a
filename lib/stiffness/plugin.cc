// <xstiff/stiffness.h>: the plugin for programs that step MuJoCo themselves. The same builder,
// spring force and dispatch as xstiff's own runs (sim/simulation.cc), attached instead of bound.
#include <xstiff/stiffness.h>

#include "common/errors.h"
#include "stiffness/bias_cancellation.h"
#include "stiffness/model_custom_stiffness.h"
#include "stiffness/plugin_version.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {
namespace {

std::string VersionName(int version) {
  return std::to_string(version / 100) + "." + std::to_string(version / 10 % 10) + "." + std::to_string(version % 10);
}

}  // namespace

void CheckMujocoVersion(int runtime_version) {
  if (runtime_version == mjVERSION_HEADER) return;
  throw MujocoVersionError("xstiff " XSTIFF_VERSION " was built against MuJoCo " + VersionName(mjVERSION_HEADER) +
                           " (mjVERSION_HEADER " + std::to_string(mjVERSION_HEADER) +
                           ") but this program runs MuJoCo " + VersionName(runtime_version) + " (mj_version() " +
                           std::to_string(runtime_version) +
                           "); rebuild xstiff against the MuJoCo the program links");
}

std::vector<std::string> AttachStiffness(const mjModel* m, mjData* d, const StiffnessSpec& spec,
                                         const AttachOptions& options) {
  CheckMujocoVersion(mj_version());
  if (!m || !d) throw InputError("AttachStiffness: null model or data");
  const std::vector<double> q(d->qpos, d->qpos + m->nq), qd(d->qvel, d->qvel + m->nv);
  BuiltStiffness built = BuildStiffness(m, spec, q, qd);
  std::vector<std::string> warnings = std::move(built.warnings);
  auto set = std::make_unique<PassiveForceSet>(m, d);
  set->Push(MakeSpringForce(m, std::move(built)));
  if (options.cancel_bias) set->Push(std::make_unique<BiasCancellation>(m));
  AttachPassiveForces(std::move(set));
  return warnings;
}

std::vector<std::string> AttachStiffness(const mjModel* m, mjData* d, const AttachOptions& options) {
  CheckMujocoVersion(mj_version());
  if (!m || !d) throw InputError("AttachStiffness: null model or data");
  const std::optional<StiffnessSpec> spec = StiffnessFromModel(m);
  if (!spec) throw InputError("the model has no <custom> text xstiff_law: nothing to attach (docs/stiffness.md)");
  return AttachStiffness(m, d, *spec, options);
}

void DetachStiffness(const mjModel* m, const mjData* d) { DetachPassiveForces(m, d); }

const char* PluginVersion() { return XSTIFF_VERSION; }

int PluginMujocoVersion() { return mjVERSION_HEADER; }

}  // namespace xstiff
