#include "scenario/expectations_section.h"

#include <algorithm>

#include "metrics/metric_names.h"

namespace xstiff {

void ParseMetrics(const YamlReader& r, const YAML::Node& node, const std::string& label, Scenario& s) {
  auto path = [&](const std::string& key) { return "metrics." + key + label; };
  r.RejectUnknownKeys(node, "metrics" + label, {"omega_nominal", "skip"});
  if (node["omega_nominal"]) {
    // 0 is the default written out: the law's √λ or √k (or none), already set
    const double omega = r.NonNegativeNumber(node["omega_nominal"], path("omega_nominal"));
    if (omega > 0) s.metrics.omega_nominal = omega;
  }
  if (node["skip"]) s.metrics.skip = r.NonNegativeNumber(node["skip"], path("skip"));
  if (s.metrics.skip >= s.duration) r.Fail(node["skip"], path("skip"), "must be shorter than the duration");
}

void ParseDivergence(const YamlReader& r, const YAML::Node& node, const std::string& label, Scenario& s) {
  if (!std::holds_alternative<FreeSimulationSpec>(s.kind)) {
    r.Fail(node, "divergence" + label,
           "only for free simulations: optimal_control and robot runs are driven by motors that add energy, "
           "so only a non-finite state, MuJoCo's bad-qacc warning (and the robot's limits) stop them");
  }
  r.RejectUnknownKeys(node, "divergence" + label, {"energy_growth"});
  if (node["energy_growth"]) {
    s.divergence.energy_growth = r.NonNegativeNumber(node["energy_growth"], "divergence.energy_growth" + label);
  }
}

std::vector<std::string> KnownMetricNames(const std::vector<std::string>& joints, const Scenario& s) {
  // the run's own metrics cover the joints that take part; a throw's cover every joint
  std::vector<std::string> known = MetricNames(s.joints.empty() ? joints : s.joints);
  if (s.optimal_control()) for (const std::string& name : ThrowMetricNames(joints)) known.push_back(name);
  if (s.motor_side() && !s.optimal_control()) {
    for (const std::string& name : MotorModeMetricNames()) known.push_back(name);
  }
  if (s.optimal_control() && s.motors && s.motors->control == MotorControl::kVelocityLoop) {
    for (const std::string& name : MotorLoopMetricNames(!s.motors->loop_sweep.empty())) known.push_back(name);
  }
  if (s.optimal_control() && s.motors && s.motors->control == MotorControl::kTorque) {
    for (const std::string& name : MotorThrowMetricNames()) known.push_back(name);
  }
  if (s.optimal_control() && s.optimal_control()->vsa) {
    for (const std::string& name : VsaThrowMetricNames()) known.push_back(name);
  }
  if (s.optimal_control() && s.optimal_control()->refine > 0) {
    for (const std::string& name : RefineMetricNames()) known.push_back(name);
  }
  if (s.virtual_coupling()) {
    for (const std::string& name : VirtualCouplingMetricNames(s.stiffness.joints)) known.push_back(name);
  }
  return known;
}

void ParseExpectations(const YamlReader& r, const YAML::Node& node, const std::string& label,
                       const std::vector<std::string>& joints, Scenario& s) {
  r.RequireMap(node, "expect" + label);
  const std::vector<std::string> known = KnownMetricNames(joints, s);
  for (const auto& item : node) {
    const std::string metric = r.String(item.first, "expect" + label);
    const std::string path = "expect." + metric + label;
    if (std::find(known.begin(), known.end(), metric) == known.end()) {
      r.Fail(item.first, path, "unknown metric; expected one of: " + Join(known, ", "));
    }
    r.RejectUnknownKeys(item.second, path, {"min", "max"});
    Expectation e;
    e.metric = metric;
    e.location = r.Where(item.first);
    if (item.second["min"]) e.min = r.Number(item.second["min"], path + ".min");
    if (item.second["max"]) e.max = r.Number(item.second["max"], path + ".max");
    if (!e.min && !e.max) r.Fail(item.second, path, "expected min, max or both");
    if (e.min && e.max && *e.min > *e.max) r.Fail(item.second, path, "min is greater than max");
    s.expect.push_back(e);
  }
}

}  // namespace xstiff
