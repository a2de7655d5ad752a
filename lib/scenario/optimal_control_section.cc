// Parsing and writing of `optimal_control:`; the only place its YAML is read.
#include "scenario/optimal_control_section.h"

#include <cmath>
#include <sstream>

#include "stiffness/stiffness_builder.h"

namespace xstiff {
namespace {

const std::vector<std::string> kKeys = {"T",     "N",          "theta_dot_max", "objective", "direction",
                                        "hessian", "guess",    "seed",          "multistart", "q_min",
                                        "q_max", "link_velocity_max", "tol",    "max_iter", "linear_solver", "vsa", "refine", "scaling"};
const std::vector<std::string> kVsaKeys = {"kind", "min", "max", "w_max"};
constexpr double kNoBound = 1e20;  // Ipopt reads |bound| ≥ 1e19 as none

// a whole number in [lo, hi]
long Integer(const YamlReader& r, const YAML::Node& node, const std::string& path, long lo, double hi) {
  const double v = r.Number(node, path);
  if (v != std::floor(v) || v < lo || v > hi) {
    std::ostringstream msg;
    msg << "expected a whole number in [" << lo << ", " << hi << "], got " << node.Scalar();
    r.Fail(node, path, msg.str());
  }
  return static_cast<long>(v);
}

// key present, and not an empty list
bool Given(const YAML::Node& node, const char* key) {
  return node[key] && !(node[key].IsSequence() && node[key].size() == 0);
}

class SectionParser {
 public:
  SectionParser(const YamlReader& r, const std::string& label, const mjModel* m,
                const std::vector<std::string>& joints)
      : r_(r), label_(label), m_(m), joints_(joints) {}

  OptimalControlSpec Parse(const YAML::Node& node, const Scenario& s) {
    r_.RejectUnknownKeys(node, Path(""), kKeys);
    OptimalControlSpec spec;
    if (node["T"]) spec.T = r_.PositiveNumber(node["T"], Path("T"));
    if (node["N"]) spec.N = static_cast<int>(Integer(r_, node["N"], Path("N"), 1, 100000));
    if (node["theta_dot_max"]) spec.theta_dot_max = r_.PositiveNumber(node["theta_dot_max"], Path("theta_dot_max"));
    if (node["objective"]) spec.objective = r_.Enum(node["objective"], Path("objective"), kOcpObjectiveNames);
    if (node["direction"]) {
      spec.direction = r_.Numbers(node["direction"], Path("direction"));
      const bool three = spec.direction.size() == 3;
      if (!three || std::hypot(spec.direction[0], spec.direction[1], spec.direction[2]) == 0) {
        r_.Fail(node["direction"], Path("direction"), "expected three numbers [x, y, z], not all zero (world frame)");
      }
    }
    if (node["hessian"]) spec.hessian = r_.Enum(node["hessian"], Path("hessian"), kOcpHessianNames);
    if (node["linear_solver"]) {
      spec.linear_solver = r_.Enum(node["linear_solver"], Path("linear_solver"), kOcpLinearSolverNames);
    }
    if (node["scaling"]) spec.scaling = r_.Enum(node["scaling"], Path("scaling"), kOcpScalingNames);
    if (node["guess"]) spec.guess = r_.Enum(node["guess"], Path("guess"), kOcpGuessNames);
    if (node["seed"]) spec.seed = static_cast<std::uint64_t>(Integer(r_, node["seed"], Path("seed"), 0, 9007199254740992.0));
    if (node["multistart"]) spec.multistart = static_cast<int>(Integer(r_, node["multistart"], Path("multistart"), 1, 1000));
    if (node["tol"]) spec.tol = r_.PositiveNumber(node["tol"], Path("tol"));
    if (node["max_iter"]) spec.max_iter = static_cast<int>(Integer(r_, node["max_iter"], Path("max_iter"), 1, 1e6));
    if (node["refine"]) {
      spec.refine = static_cast<int>(Integer(r_, node["refine"], Path("refine"), 1, 100000));
      if (spec.refine <= spec.N) {
        r_.Fail(node["refine"], Path("refine"), "must be more intervals than N = " + std::to_string(spec.N) + " (the grid it refines)");
      }
    }

    std::vector<double> lo(joints_.size(), -kNoBound), hi(joints_.size(), kNoBound);
    for (int j = 0; j < m_->njnt; ++j) {
      if (!m_->jnt_limited[j]) continue;
      lo[m_->jnt_dofadr[j]] = m_->jnt_range[2 * j];
      hi[m_->jnt_dofadr[j]] = m_->jnt_range[2 * j + 1];
    }
    // an empty list is the default written out (the resolved scenario's)
    if (Given(node, "q_min")) spec.q_min = r_.JointValues(node["q_min"], Path("q_min"), joints_, lo);
    if (Given(node, "q_max")) spec.q_max = r_.JointValues(node["q_max"], Path("q_max"), joints_, hi);
    if (Given(node, "link_velocity_max")) {
      spec.link_velocity_max = r_.JointValues(node["link_velocity_max"], Path("link_velocity_max"), joints_,
                                              std::vector<double>(joints_.size(), kNoBound));
      for (double v : spec.link_velocity_max) {
        if (!(v > 0)) r_.Fail(node["link_velocity_max"], Path("link_velocity_max"), "expected positive bounds (rad/s)");
      }
    }
    // the fixed initial state must be feasible
    const std::vector<double>& q_min = spec.q_min.empty() ? lo : spec.q_min;
    const std::vector<double>& q_max = spec.q_max.empty() ? hi : spec.q_max;
    for (size_t i = 0; i < joints_.size(); ++i) {
      if (s.initial.q[i] < q_min[i] || s.initial.q[i] > q_max[i]) {
        r_.Fail(node["q_min"] ? node["q_min"] : (node["q_max"] ? node["q_max"] : node), Path("q_min"),
                "the initial q of joint " + joints_[i] + " lies outside [q_min, q_max]; widen the range or move initial.q");
      }
    }
    CheckScenario(node, s, spec);
    if (node["vsa"]) spec.vsa = ParseVsa(node["vsa"], s, spec);
    return spec;
  }

 private:
  std::string Path(const std::string& key) const {
    return (key.empty() ? "optimal_control" : "optimal_control." + key) + label_;
  }

  // vsa: {kind, min, max, w_max}, all required but kind (coupled)
  OcpVsaSpec ParseVsa(const YAML::Node& node, const Scenario& s, const OptimalControlSpec&) const {
    const std::string path = Path("vsa");
    if (!node.IsMap()) r_.Fail(node, path, "expected a map {kind, min, max, w_max}");
    r_.RejectUnknownKeys(node, path, kVsaKeys);
    OcpVsaSpec v;
    if (node["kind"]) v.kind = r_.Enum(node["kind"], path + ".kind", kVsaKindNames);
    for (const char* key : {"min", "max", "w_max"}) {
      if (!node[key]) r_.Fail(node, path, std::string("missing ") + key + " (vsa needs min, max and w_max)");
    }
    v.min = r_.Number(node["min"], path + ".min");
    v.max = r_.Number(node["max"], path + ".max");
    v.w_max = r_.Number(node["w_max"], path + ".w_max");
    if (!(v.min > 0)) r_.Fail(node["min"], path + ".min", "must be positive: K(t) must stay positive definite");
    if (!(v.max >= v.min)) r_.Fail(node["max"], path + ".max", "must be at least vsa.min");
    if (!(v.w_max >= 0)) r_.Fail(node["w_max"], path + ".w_max", "must be zero or positive (0: the stiffness stays fixed)");
    // the scenario's K must be a member of the family, and inside [min, max]
    const BuiltStiffness built = r_.Located(node, path, [&] { return BuildStiffness(m_, s.stiffness, s.initial.q); });
    const VsaFamily family = MakeVsaFamily(v.kind, built.M_ref, built.K_ref);
    if (family.residual > 1e-9) {  // round-off of the law's own K
      r_.Fail(node["kind"] ? node["kind"] : node, path + ".kind",
              std::string("the scenario's K is not of the ") + NameOf(kVsaKindNames, v.kind) +
                  " form (coupled: stiffness.law scaled_inertia; uncoupled_common: diagonal with equal k; "
                  "uncoupled_each: diagonal)");
    }
    for (Eigen::Index j = 0; j < family.s0.size(); ++j) {
      if (family.s0[j] < v.min * (1 - 1e-12) || family.s0[j] > v.max * (1 + 1e-12)) {
        std::ostringstream msg;
        msg << "the scenario's stiffness (" << family.s0[j] << ") lies outside [min, max] = [" << v.min << ", " << v.max
            << "]; s(0) is the scenario's K";
        r_.Fail(node, path, msg.str());
      }
    }
    return v;
  }

  // what Eq. (12) as transcribed can and cannot represent
  void CheckScenario(const YAML::Node& node, const Scenario& s, const OptimalControlSpec& spec) const {
    const StiffnessSpec& k = s.stiffness;
    if (k.law == "none") r_.Fail(node, Path(""), "needs a spring: set stiffness.law to scaled_inertia, diagonal or matrix");
    // built already by the stiffness section, so this cannot fail; scaled_inertia in mode
    // configuration is the one law today whose K changes with q
    if (!r_.Located(node, Path(""), [&] { return BuildStiffness(m_, k, s.initial.q); }).law->IsConstant()) {
      r_.Fail(node, Path(""), "needs a constant K (Eq. 10): use stiffness.mode fixed, K = lambda·M(q_ref)");
    }
    if (!k.joints.empty() && k.joints != joints_) {
      r_.Fail(node, Path(""), "the stiffness must act on every joint in model order (" + Join(joints_, ", ") +
                                  "); leave stiffness.joints out");
    }
    if (s.cancel_bias) r_.Fail(node, Path(""), "cancel_bias is not part of Eq. (12); set cancel_bias: false");
    for (double c : s.damping) {
      if (c != 0) r_.Fail(node, Path(""), "joint damping is not part of the transcription of Eq. (12); remove damping");
    }
    for (double qd : s.initial.qd) {
      if (qd != 0) r_.Fail(node, Path(""), "the throw starts at rest (x(0) = [theta0, q0, 0]); set initial.qd to 0");
    }
    const double steps = spec.T / s.timestep;
    if (steps < 1 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-9 * steps) {
      std::ostringstream msg;
      msg << "T = " << spec.T << " s must be a whole number of timesteps (" << s.timestep << " s) for the replay";
      r_.Fail(node["T"] ? node["T"] : node, Path("T"), msg.str());
    }
    if (steps > kMaxRunSteps) {
      r_.Fail(node["T"] ? node["T"] : node, Path("T"),
              "T / timestep exceeds " + std::to_string(static_cast<long>(kMaxRunSteps)) + " replay steps");
    }
    if (s.metrics.skip >= spec.T) r_.Fail(node["T"] ? node["T"] : node, Path("T"), "metrics.skip must be shorter than T");
  }

  const YamlReader& r_;
  std::string label_;
  const mjModel* m_;
  const std::vector<std::string>& joints_;
};

void Numbers(YAML::Emitter& out, const std::vector<double>& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << v;
  out << YAML::EndSeq;
}

}  // namespace

void ParseOptimalControl(const YamlReader& r, const YAML::Node& node, const std::string& label,
                         const mjModel* m, const std::vector<std::string>& joints, Scenario& s) {
  s.kind = SectionParser(r, label, m, joints).Parse(node, s);
  s.duration = s.optimal_control()->T;
}

void WriteOptimalControl(YAML::Emitter& out, const OptimalControlSpec& spec) {
  out << YAML::BeginMap;
  out << YAML::Key << "T" << YAML::Value << spec.T;
  out << YAML::Key << "N" << YAML::Value << spec.N;
  out << YAML::Key << "theta_dot_max" << YAML::Value << spec.theta_dot_max;
  out << YAML::Key << "objective" << YAML::Value << NameOf(kOcpObjectiveNames, spec.objective);
  out << YAML::Key << "direction" << YAML::Value;
  Numbers(out, spec.direction);
  out << YAML::Key << "hessian" << YAML::Value << NameOf(kOcpHessianNames, spec.hessian);
  out << YAML::Key << "linear_solver" << YAML::Value << NameOf(kOcpLinearSolverNames, spec.linear_solver);
  out << YAML::Key << "guess" << YAML::Value << NameOf(kOcpGuessNames, spec.guess);
  out << YAML::Key << "seed" << YAML::Value << spec.seed;
  out << YAML::Key << "multistart" << YAML::Value << spec.multistart;
  out << YAML::Key << "q_min" << YAML::Value;
  Numbers(out, spec.q_min);
  out << YAML::Key << "q_max" << YAML::Value;
  Numbers(out, spec.q_max);
  out << YAML::Key << "link_velocity_max" << YAML::Value;
  Numbers(out, spec.link_velocity_max);
  out << YAML::Key << "tol" << YAML::Value << spec.tol;
  out << YAML::Key << "max_iter" << YAML::Value << spec.max_iter;
  if (spec.refine > 0) out << YAML::Key << "refine" << YAML::Value << spec.refine;
  // written when asked for: a scenario without it resolves to what it did before the key
  if (spec.scaling != OcpScaling::kNone) out << YAML::Key << "scaling" << YAML::Value << NameOf(kOcpScalingNames, spec.scaling);
  if (spec.vsa) {
    out << YAML::Key << "vsa" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "kind" << YAML::Value << NameOf(kVsaKindNames, spec.vsa->kind);
    out << YAML::Key << "min" << YAML::Value << spec.vsa->min;
    out << YAML::Key << "max" << YAML::Value << spec.vsa->max;
    out << YAML::Key << "w_max" << YAML::Value << spec.vsa->w_max;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace xstiff
