#include "scenario/scenario_model.h"

#include <sstream>

#include "common/errors.h"

namespace xstiff {
namespace {

std::string Line(const std::string& what, const std::string& name, double value, const char* unit) {
  std::ostringstream out;
  out << what << ": " << name << " " << value << " " << unit;
  return out.str();
}

// MJCF attribute text
std::string XmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void SilenceActuator(mjModel* m, int i) {
  mju_zero(m->actuator_gainprm + i * mjNGAIN, mjNGAIN);
  mju_zero(m->actuator_biasprm + i * mjNBIAS, mjNBIAS);
}

namespace {

// The scenario's options and clean start (header) applied to a compiled model.
void ApplyScenarioSettings(const Scenario& s, mjModel* m) {
  m->opt.timestep = s.timestep;
  switch (s.integrator) {
    case Integrator::kEuler: m->opt.integrator = mjINT_EULER; break;
    case Integrator::kRK4: m->opt.integrator = mjINT_RK4; break;
    case Integrator::kImplicit: m->opt.integrator = mjINT_IMPLICIT; break;
  }
  if (!s.gravity) mju_zero3(m->opt.gravity);

  // start clean (header): the model's own forces off unless the scenario keeps them
  if (s.model_actuators == ModelActuators::kOff) {
    for (int i = 0; i < m->nu; ++i) SilenceActuator(m, i);
  }
  mju_zero(m->jnt_stiffness, m->njnt);
  if (!s.damping_model) {
    mju_zero(m->dof_damping, m->nv);
    mju_zero(m->dof_frictionloss, m->nv);
  }
  ApplyDamping(m, s.damping);
}

}  // namespace

ModelPtr PrepareModel(const Scenario& s) {
  ModelPtr m = LoadModel(s.model);
  ApplyScenarioSettings(s, m.get());
  return m;
}

std::string MotorActuatorName(const std::string& joint) { return "xstiff_motor:" + joint; }
std::string MotorRateActuatorName(const std::string& joint) { return "xstiff_motor_rate:" + joint; }

MotorSlots FindMotorSlots(const mjModel* m, const std::vector<std::string>& joints) {
  MotorSlots slots;
  for (const std::string& j : joints) {
    const int theta = mj_name2id(m, mjOBJ_ACTUATOR, MotorActuatorName(j).c_str());
    const int rate = mj_name2id(m, mjOBJ_ACTUATOR, MotorRateActuatorName(j).c_str());
    XSTIFF_CHECK(theta >= 0 && rate >= 0 && m->actuator_dyntype[theta] == mjDYN_USER &&
                 m->actuator_dyntype[rate] == mjDYN_USER);
    // MuJoCo 2.2.2 keeps the stateful actuators last: actuator i owns act[i − (nu − na)]
    slots.theta_actuator.push_back(theta);
    slots.rate_actuator.push_back(rate);
    slots.theta_act.push_back(theta - (m->nu - m->na));
    slots.rate_act.push_back(rate - (m->nu - m->na));
  }
  slots.work_actuator = mj_name2id(m, mjOBJ_ACTUATOR, kMotorWorkActuatorName);
  XSTIFF_CHECK(slots.work_actuator >= 0 && m->actuator_dyntype[slots.work_actuator] == mjDYN_USER);
  slots.work_act = slots.work_actuator - (m->nu - m->na);
  return slots;
}

std::shared_ptr<const PreparedModel> PrepareRunModel(const Scenario& s) {
  CompiledModel c = CompileModelFile(s.model);
  auto prepared = std::make_shared<PreparedModel>();
  prepared->key = PreparationKey(s);
  if (s.motor_side()) {
    // the motor side of Eq. (9), two "user" activations per motor, θ and θ̇ (motor_side.h)
    std::string motors = "<actuator>";
    auto user = [&](const std::string& name, const std::string& joint) {
      motors += "<general name=\"" + XmlEscaped(name) + "\" joint=\"" + XmlEscaped(joint) +
                "\" dyntype=\"user\" gainprm=\"0\" biasprm=\"0 0 0\"/>";
    };
    for (const std::string& j : s.motors->joints) user(MotorActuatorName(j), j);
    for (const std::string& j : s.motors->joints) user(MotorRateActuatorName(j), j);
    user(kMotorWorkActuatorName, s.motors->joints.front());  // W = ∫θ̇ᵀτ dt (a transmission is required: no force)
    motors += "</actuator>";
    c.model = CompileModelFiles(s.model, c.files, motors);
  } else if (s.optimal_control()) {
    // the motors of Eq. (12), one per joint, added to the same bytes (MuJoCo 2.2.2 has no model editing)
    std::string motors = "<actuator>";
    for (const ScalarJoint& j : ScalarJoints(c.model.get())) {
      motors += "<general name=\"" + XmlEscaped(MotorActuatorName(j.name)) + "\" joint=\"" + XmlEscaped(j.name) +
                "\" dyntype=\"integrator\" gainprm=\"0\" biasprm=\"0 0 0\"/>";
    }
    motors += "</actuator>";
    c.model = CompileModelFiles(s.model, c.files, motors);
  }
  ApplyScenarioSettings(s, c.model.get());  // the motors have no gain or bias: silencing them changes nothing
  prepared->model = std::shared_ptr<const mjModel>(c.model.release(), ModelDeleter());
  prepared->files = std::move(c.files);
  return prepared;
}

std::shared_ptr<const PreparedModel> PreparedModelOf(const Scenario& s) {
  if (s.prepared && s.prepared->key == PreparationKey(s)) return s.prepared;
  return PrepareRunModel(s);
}

std::string PreparationKey(const Scenario& s) {
  std::ostringstream key;
  key << std::hexfloat << s.model << '\n' << s.timestep << ' ' << static_cast<int>(s.integrator) << ' ' << s.gravity << ' '
      << s.damping_model << ' ' << static_cast<int>(s.model_actuators) << ' ' << (s.optimal_control() != nullptr) << " [";
  for (double d : s.damping) key << ' ' << d;
  key << " ]";
  if (s.motor_side()) {  // the motor side's actuators (none without it: the key is what it was)
    key << " motors";
    for (const std::string& j : s.motors->joints) key << ' ' << j.size() << ':' << j;
  }
  return key.str();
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

std::vector<std::string> ModelSettingsLeftOn(const Scenario& s, const mjModel* m) {
  std::vector<std::string> lines;
  for (const ScalarJoint& j : ScalarJoints(m)) {
    const int dof = j.dof_adr;
    if (m->dof_damping[dof] != 0) {
      lines.push_back(Line(s.damping.empty() ? "damping (model)" : "damping (scenario)", j.name, m->dof_damping[dof],
                           "N·m·s/rad"));
    }
    if (m->dof_frictionloss[dof] != 0) lines.push_back(Line("frictionloss (model)", j.name, m->dof_frictionloss[dof], "N·m"));
    // a hinge's armature is a rotor inertia (kg·m²), a slide's a reflected mass (kg)
    const char* unit = m->jnt_type[j.id] == mjJNT_SLIDE ? "kg" : "kg·m²";
    if (m->dof_armature[dof] != 0) lines.push_back(Line("armature (model, part of M(q))", j.name, m->dof_armature[dof], unit));
  }
  for (int i = 0; i < m->nu; ++i) {
    bool acts = false;
    for (int k = 0; k < mjNGAIN; ++k) acts = acts || m->actuator_gainprm[i * mjNGAIN + k] != 0;
    for (int k = 0; k < mjNBIAS; ++k) acts = acts || m->actuator_biasprm[i * mjNBIAS + k] != 0;
    if (!acts) continue;
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, i);
    lines.push_back("actuator (model, kept): " + (name ? std::string(name) : "#" + std::to_string(i)));
  }
  return lines;
}

}  // namespace xstiff
