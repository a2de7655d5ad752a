// The resolved scenario, every default written out, saved beside each run's output so a
// result can always be traced to exactly what produced it. It loads again as a scenario file
// (scenario_loader.cc, ParseResolvedKeys) and resolves to the same text.
#include <yaml-cpp/yaml.h>

#include "scenario/optimal_control_section.h"
#include "scenario/virtual_coupling_section.h"
#include "scenario/motors_section.h"
#include "scenario/render_section.h"
#include "scenario/scenario.h"
#include "scenario/stiffness_section.h"

namespace xstiff {
namespace {

void Numbers(YAML::Emitter& out, const std::vector<double>& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << v;
  out << YAML::EndSeq;
}

}  // namespace

std::string ResolvedScenarioYaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "variant" << YAML::Value << s.variant;
  out << YAML::Key << "description" << YAML::Value << s.description;
  out << YAML::Key << "source_file" << YAML::Value << s.source_file;
  out << YAML::Key << "source_hash" << YAML::Value << s.source_hash;
  out << YAML::Key << "model" << YAML::Value << s.model;
  out << YAML::Key << "duration" << YAML::Value << s.duration;
  out << YAML::Key << "timestep" << YAML::Value << s.timestep;
  out << YAML::Key << "integrator" << YAML::Value << NameOf(kIntegratorNames, s.integrator);
  out << YAML::Key << "gravity" << YAML::Value << s.gravity;
  out << YAML::Key << "cancel_bias" << YAML::Value << s.cancel_bias;
  out << YAML::Key << "damping" << YAML::Value;
  if (s.damping_model) {
    out << "model";
  } else {
    Numbers(out, s.damping);
  }
  // written only when kept, so the resolved scenarios of models without actuators stay as they were
  if (s.model_actuators != ModelActuators::kOff) {
    out << YAML::Key << "model_actuators" << YAML::Value << NameOf(kModelActuatorsNames, s.model_actuators);
  }
  // written only when a subset takes part: the scenarios that use every joint stay as they were
  if (!s.joints.empty()) out << YAML::Key << "joints" << YAML::Value << YAML::Flow << s.joints;

  out << YAML::Key << "initial" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "q" << YAML::Value;
  Numbers(out, s.initial.q);
  out << YAML::Key << "qd" << YAML::Value;
  Numbers(out, s.initial.qd);
  // written only when set: the scenarios that start inside their limits stay as they were
  if (s.initial.allow_at_limit) out << YAML::Key << "allow_at_limit" << YAML::Value << true;
  out << YAML::EndMap;

  WriteStiffness(out, s.stiffness);

  out << YAML::Key << "record" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rate" << YAML::Value << s.record.rate;
  out << YAML::Key << "site" << YAML::Value << s.record.site;
  out << YAML::EndMap;

  out << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "omega_nominal" << YAML::Value << s.metrics.omega_nominal;
  out << YAML::Key << "skip" << YAML::Value << s.metrics.skip;
  out << YAML::EndMap;

  if (std::holds_alternative<FreeSimulationSpec>(s.kind)) {  // the loader allows it for free simulations only
    out << YAML::Key << "divergence" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "energy_growth" << YAML::Value << s.divergence.energy_growth;
    out << YAML::EndMap;
  }

  out << YAML::Key << "expect" << YAML::Value << YAML::BeginMap;
  for (const Expectation& e : s.expect) {
    out << YAML::Key << e.metric << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (e.min) out << YAML::Key << "min" << YAML::Value << *e.min;
    if (e.max) out << YAML::Key << "max" << YAML::Value << *e.max;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  if (s.optimal_control()) {
    out << YAML::Key << "optimal_control" << YAML::Value;
    WriteOptimalControl(out, *s.optimal_control());
  }
  if (s.virtual_coupling()) WriteVirtualCoupling(out, *s.virtual_coupling());
  if (s.render) WriteRenderSection(out, *s.render);
  WriteMotorsSection(out, s);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace xstiff
