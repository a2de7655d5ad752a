// `robot:` and `virtual:` of a virtual-coupling scenario, and the checks the core keys must pass
// for such a run; `interactions:` is in interactions_section.cc.
#include "scenario/virtual_coupling_section.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "common/join.h"
#include "model/model_numerics.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {

void ParseInteractions(const YamlReader& r, const YAML::Node& node, const std::string& label, const mjModel* m,
                       const std::vector<std::string>& names, const std::vector<std::string>& active,
                       double duration, const std::string& dir, std::vector<InteractionSpec>& out);
void WriteInteractions(YAML::Emitter& out, const std::vector<InteractionSpec>& interactions);

namespace {

const std::vector<std::string> kPaperActiveJoints = {"joint1", "joint2", "joint4"};  // paper §3.2 footnote

// where: the place of an error about a value the file does not give (robot:, else virtual:)
void ParseRobot(const YamlReader& r, const YAML::Node& node, const YAML::Node& where, const std::string& label,
                const mjModel* m, const Scenario& s, RobotSpec& robot) {
  const std::string path = "robot" + label;
  if (node) {
    r.RejectUnknownKeys(node, path, {"control_rate", "filter_cutoff", "stiffness", "damping_ratio", "velocity_limit",
                                     "acceleration_limit", "jerk_limit", "torque_limit", "abort_on_limit"});
    if (node["control_rate"]) robot.control_rate = r.PositiveNumber(node["control_rate"], path + ".control_rate");
    if (node["filter_cutoff"]) robot.filter_cutoff = r.PositiveNumber(node["filter_cutoff"], path + ".filter_cutoff");
    if (node["damping_ratio"]) robot.damping_ratio = r.PositiveNumber(node["damping_ratio"], path + ".damping_ratio");
    if (node["abort_on_limit"]) robot.abort_on_limit = r.Bool(node["abort_on_limit"], path + ".abort_on_limit");
  }
  const double ticks = 1.0 / (robot.control_rate * s.timestep);
  if (ticks < 1 - 1e-9 || std::abs(ticks - std::round(ticks)) > 1e-6 * ticks) {
    r.Fail(node && node["control_rate"] ? node["control_rate"] : where, path + ".control_rate",
           "1/control_rate must be a whole number of timesteps");
  }
  // per-joint values: given here, else the model's <custom> numerics; resolved now (so the
  // resolved scenario shows them and a bad one fails at load, not mid-run)
  const std::pair<const char*, std::vector<double>*> keys[] = {
      {"stiffness", &robot.stiffness},       {"velocity_limit", &robot.velocity_limit},
      {"acceleration_limit", &robot.acceleration_limit}, {"jerk_limit", &robot.jerk_limit},
      {"torque_limit", &robot.torque_limit}};
  std::vector<std::string> missing;  // keys neither given nor in the model
  const char* numerics[] = {"franka_joint_impedance", "franka_velocity_limit", "franka_acceleration_limit",
                            "franka_jerk_limit", "franka_torque_limit"};
  for (size_t i = 0; i < 5; ++i) {
    const bool given = node && node[keys[i].first];
    const YAML::Node value = given ? node[keys[i].first] : where;
    if (given) {
      *keys[i].second = r.Numbers(value, path + "." + keys[i].first);
      if (keys[i].second->empty()) {
        r.Fail(value, path + "." + keys[i].first, "expected one value or one per joint, got an empty list");
      }
      for (double v : *keys[i].second) {
        if (!(v > 0)) r.Fail(value, path + "." + keys[i].first, "expected positive values");
      }
    }
    if (!given && mj_name2id(m, mjOBJ_NUMERIC, numerics[i]) < 0) {
      missing.push_back(keys[i].first);  // named together below: a non-Panda arm lacks them all
      continue;
    }
    try {
      const Eigen::VectorXd resolved = PerJointValues(m, *keys[i].second, numerics[i], keys[i].first);
      keys[i].second->assign(resolved.data(), resolved.data() + resolved.size());  // written out resolved
    } catch (const InputError& e) {
      r.Fail(value, path + "." + keys[i].first, e.what());
    }
  }
  if (!missing.empty()) {
    std::vector<std::string> numeric_names;
    for (size_t i = 0; i < 5; ++i) {
      if (std::find(missing.begin(), missing.end(), keys[i].first) != missing.end()) numeric_names.push_back(numerics[i]);
    }
    r.Fail(node ? node : where, path,
           "not given, and the model has no <custom> numerics for them (" + Join(numeric_names, ", ") + "): set " +
               Join(missing, ", ") + " under robot: (one value, or one per joint: " + std::to_string(m->nv) +
               "); docs/panda.md lists the Panda's as an example");
  }
}

void ParseVirtual(const YamlReader& r, const YAML::Node& node, const std::string& label, const Scenario& s,
                  VirtualSpec& v) {
  const std::string path = "virtual" + label;
  if (node.IsNull()) return;  // `virtual:` alone: all defaults
  r.RejectUnknownKeys(node, path, {"tau_ext_filter", "tau_ext_noise", "seed", "free_from"});
  if (node["tau_ext_filter"]) v.tau_ext_filter = r.NonNegativeNumber(node["tau_ext_filter"], path + ".tau_ext_filter");
  if (node["tau_ext_noise"]) v.tau_ext_noise = r.NonNegativeNumber(node["tau_ext_noise"], path + ".tau_ext_noise");
  if (node["seed"]) {
    const double seed = r.NonNegativeNumber(node["seed"], path + ".seed");
    if (seed != std::floor(seed) || seed > 9.007199254740992e15) r.Fail(node["seed"], path + ".seed", "expected a whole number");
    v.seed = static_cast<uint64_t>(seed);
  }
  // -1 is the default written out: the end of the last interaction
  if (node["free_from"] && !(node["free_from"].IsScalar() && node["free_from"].Scalar() == "-1")) {
    v.free_from = r.NonNegativeNumber(node["free_from"], path + ".free_from");
    if (v.free_from >= s.duration) r.Fail(node["free_from"], path + ".free_from", "must be shorter than the duration");
  }
}

}  // namespace

void ParseVirtualCoupling(const YamlReader& r, const YAML::Node& doc, const std::string& label, const mjModel* m,
                          const std::vector<std::string>& names, const std::string& dir, Scenario& s) {
  if (!doc["virtual"]) {
    for (const char* key : {"robot", "interactions"}) {
      if (doc[key]) r.Fail(doc[key], key + label, "only for a virtual-coupling run: add a `virtual:` section");
    }
    return;
  }
  const YAML::Node node = doc["virtual"];
  if (!node.IsNull()) r.RequireMap(node, "virtual" + label);
  // what the core keys must be for a 1 kHz velocity-interface loop
  if (s.integrator == Integrator::kRK4) {
    r.Fail(doc["integrator"] ? doc["integrator"] : node, "integrator" + label,
           "a virtual-coupling run steps with mj_step1/mj_step2, which has no RK4; set integrator: Euler");
  }
  if (s.cancel_bias) r.Fail(doc["cancel_bias"], "cancel_bias" + label, "has no meaning for a virtual-coupling run");
  for (double qd : s.initial.qd) {
    if (qd != 0) {
      r.Fail(doc["initial"], "initial.qd" + label,
             "a virtual-coupling run starts at rest (the robot needs a zero command at the start); "
             "excite it with an interaction or a q_ref away from initial.q");
    }
  }
  // the active joints are the stiffness law's joints; the paper's 1, 2, 4 if none are named
  if (s.stiffness.joints.empty()) {
    const bool has_paper_joints = std::all_of(kPaperActiveJoints.begin(), kPaperActiveJoints.end(), [&](const std::string& j) {
      return std::find(names.begin(), names.end(), j) != names.end();
    });
    if (!has_paper_joints || !s.stiffness.q_ref.empty() || HasPerJointValues(s.stiffness.params)) {
      r.Fail(doc["stiffness"], "stiffness.joints" + label, "name the active joints of the virtual system");
    }
    s.stiffness.joints = kPaperActiveJoints;
    try {
      BuildStiffness(m, s.stiffness, s.initial.q);
    } catch (const InputError& e) {
      r.Fail(doc["stiffness"], "stiffness" + label + " on the active joints", e.what());
    }
  }

  VirtualCouplingSpec vc;
  ParseRobot(r, doc["robot"], doc["robot"] ? r.KeyOf(doc, "robot") : r.KeyOf(doc, "virtual"), label, m, s, vc.robot);
  ParseVirtual(r, node, label, s, vc.virtual_system);
  if (doc["interactions"]) ParseInteractions(r, doc["interactions"], label, m, names, s.stiffness.joints, s.duration, dir, vc.interactions);
  s.kind = vc;
}

void WriteVirtualCoupling(YAML::Emitter& out, const VirtualCouplingSpec& vc) {
  auto numbers = [&](const char* key, const std::vector<double>& values) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << values;
  };
  const RobotSpec& robot = vc.robot;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "control_rate" << YAML::Value << robot.control_rate;
  out << YAML::Key << "filter_cutoff" << YAML::Value << robot.filter_cutoff;
  numbers("stiffness", robot.stiffness);
  out << YAML::Key << "damping_ratio" << YAML::Value << robot.damping_ratio;
  numbers("velocity_limit", robot.velocity_limit);
  numbers("acceleration_limit", robot.acceleration_limit);
  numbers("jerk_limit", robot.jerk_limit);
  numbers("torque_limit", robot.torque_limit);
  out << YAML::Key << "abort_on_limit" << YAML::Value << robot.abort_on_limit;
  out << YAML::EndMap;

  const VirtualSpec& v = vc.virtual_system;
  out << YAML::Key << "virtual" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "tau_ext_filter" << YAML::Value << v.tau_ext_filter;
  out << YAML::Key << "tau_ext_noise" << YAML::Value << v.tau_ext_noise;
  out << YAML::Key << "seed" << YAML::Value << v.seed;
  out << YAML::Key << "free_from" << YAML::Value << v.free_from;
  out << YAML::EndMap;
  WriteInteractions(out, vc.interactions);
}

}  // namespace xstiff
