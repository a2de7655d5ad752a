#include "scenario/variant_parser.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/errors.h"
#include "common/join.h"
#include "scenario/expectations_section.h"
#include "scenario/motors_section.h"
#include "scenario/render_section.h"
#include "scenario/run_kind_sections.h"
#include "scenario/scenario_model.h"
#include "scenario/stiffness_section.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;


class CoreKeys {
 public:
  CoreKeys(const YamlReader& r, std::string label) : r_(r), label_(std::move(label)) {}

  // description, model, duration, timestep, integrator, gravity, cancel_bias, damping
  void ParseTop(const YAML::Node& doc, const std::string& dir, Scenario& s) const {
    if (doc["description"]) s.description = r_.String(doc["description"], Path("description"));

    if (!doc["model"]) r_.Fail(doc, Path("model"), "missing required key: the MJCF model file");
    const std::string model = r_.String(doc["model"], Path("model"));
    s.model = fs::path(model).is_absolute() ? model : (fs::path(dir) / model).lexically_normal().string();

    if (doc["duration"]) s.duration = r_.PositiveNumber(doc["duration"], Path("duration"));
    if (doc["timestep"]) s.timestep = r_.PositiveNumber(doc["timestep"], Path("timestep"));
    if (s.timestep > s.duration) r_.Fail(doc["timestep"], Path("timestep"), "timestep is longer than the duration");
    if (s.duration / s.timestep > kMaxRunSteps) {
      const char* key = doc["timestep"] ? "timestep" : "duration";  // the key given: the other is a default
      r_.Fail(doc[key] ? doc[key] : doc, Path(key),
              "duration / timestep exceeds " + std::to_string(static_cast<long>(kMaxRunSteps)) + " steps");
    }
    if (doc["integrator"]) s.integrator = r_.Enum(doc["integrator"], Path("integrator"), kIntegratorNames);
    if (doc["gravity"]) s.gravity = r_.Bool(doc["gravity"], Path("gravity"));
    if (doc["cancel_bias"]) s.cancel_bias = r_.Bool(doc["cancel_bias"], Path("cancel_bias"));
    if (doc["model_actuators"]) {
      s.model_actuators = r_.Enum(doc["model_actuators"], Path("model_actuators"), kModelActuatorsNames);
    }
    // damping: model keeps the model's own damping and frictionloss; numbers set it per joint
    if (doc["damping"] && doc["damping"].IsScalar() && doc["damping"].Scalar() == "model") {
      s.damping_model = true;
    } else if (doc["damping"]) {
      s.damping = r_.Numbers(doc["damping"], Path("damping"));
      for (double c : s.damping) {
        if (c < 0) r_.Fail(doc["damping"], Path("damping"), "expected damping >= 0 (N·m·s/rad)");
      }
    }
  }

  // One value for all joints or one per joint; `damping: []` only as a resolved scenario's
  // default written out. Checked here, at the key, once the model's joints are known.
  void CheckDamping(const YAML::Node& doc, const std::vector<std::string>& names, bool resolved, Scenario& s) const {
    if (!doc["damping"] || s.damping_model) return;  // `damping: model`: the model's own, no count
    const size_t n = s.damping.size();
    if ((n == 0 && !resolved) || (n > 1 && n != names.size())) {
      r_.Fail(doc["damping"], Path("damping"), "expected one value or one per joint (" + std::to_string(names.size()) +
                                                   ": " + Join(names, ", ") + "), got " + std::to_string(n));
    }
  }

  void ParseInitial(const YAML::Node& node, const mjModel* m, const std::vector<std::string>& names, Scenario& s) const {
    s.initial.q.assign(m->qpos0, m->qpos0 + m->nq);
    s.initial.qd.assign(m->nv, 0.0);
    if (!node) return;
    r_.RejectUnknownKeys(node, Path("initial"), {"q", "qd", "allow_at_limit"});
    if (node["allow_at_limit"]) s.initial.allow_at_limit = r_.Bool(node["allow_at_limit"], Path("initial.allow_at_limit"));
    if (node["q"]) s.initial.q = r_.JointValues(node["q"], Path("initial.q"), names, s.initial.q);
    if (node["qd"]) s.initial.qd = r_.JointValues(node["qd"], Path("initial.qd"), names, s.initial.qd);
    for (const char* key : {"q", "qd"}) {
      if (node[key]) RequireBelowMujocoLimit(node[key], Path(std::string("initial.") + key));
    }
  }

  // A limited joint must start strictly inside its range: on or beyond it MuJoCo's limit
  // constraint acts from the first step and the run is not the free motion it reads as
  // (arm26 and Gymnasium's pusher have qpos0 on a limit). Located at initial.q, or at model
  // when the start is the model's qpos0.
  void CheckInitialWithinLimits(const YAML::Node& doc, const mjModel* m, const Scenario& s) const {
    if (s.initial.allow_at_limit || (m->opt.disableflags & mjDSBL_LIMIT)) return;
    for (const ScalarJoint& j : ScalarJoints(m)) {
      if (!m->jnt_limited[j.id]) continue;
      const double q = s.initial.q[j.qpos_adr], lo = m->jnt_range[2 * j.id], hi = m->jnt_range[2 * j.id + 1];
      if (q > lo && q < hi) continue;
      std::ostringstream msg;
      msg << "joint " << j.name << " starts at q = " << q << (q == lo || q == hi ? ", on" : ", beyond") << " its limit ["
          << lo << ", " << hi << "]: the limit's constraint force would act from the first step; start inside the "
          << "range, or set initial.allow_at_limit: true to mean it";
      const bool given = doc["initial"] && doc["initial"]["q"];
      if (!given) msg << " (initial.q is not given: the model's qpos0)";
      r_.Fail(given ? doc["initial"]["q"] : doc["model"], given ? Path("initial.q") : Path("model"), msg.str());
    }
  }

  // MuJoCo resets the whole state to qpos0 at rest when |qpos| or |qvel| exceeds mjMAXVAL
  // (1e10): a run from such a state would go on, finite and meaningless
  void RequireBelowMujocoLimit(const YAML::Node& values, const std::string& path) const {
    for (const auto& item : values) {
      const YAML::Node value = values.IsMap() ? item.second : item;
      const std::string at = values.IsMap() ? path + "." + r_.String(item.first, path) : path;
      const double v = r_.Number(value, at);
      if (!(std::abs(v) <= mjMAXVAL)) {
        r_.Fail(value, at, "|value| above 1e10 (MuJoCo's mjMAXVAL): MuJoCo would reset the state to rest");
      }
    }
  }

  // `joints:` (scenario.h): distinct joints of the model; `joints: []` only as a resolved
  // scenario's default written out (every joint)
  void ParseJoints(const YAML::Node& node, const std::vector<std::string>& names, bool resolved, Scenario& s) const {
    if (!node || (resolved && node.IsSequence() && node.size() == 0)) return;
    s.joints = r_.DistinctJointNames(node, Path("joints"), names);
  }

  // record.site: a site, else a body's frame origin (model.h RequireSiteOrBody); a body only
  // in a free run (`run_kind`: the run-kind section's key, empty for a free run)
  void ParseRecord(const YAML::Node& node, const mjModel* m, const std::string& run_kind, Scenario& s) const {
    if (node) {
      r_.RejectUnknownKeys(node, Path("record"), {"rate", "site"});
      if (node["rate"]) s.record.rate = r_.PositiveNumber(node["rate"], Path("record.rate"));
      if (node["site"]) s.record.site = r_.Name(node["site"], Path("record.site"));
    }
    if (1.0 / s.record.rate > s.duration) {
      std::ostringstream msg;
      msg << "the sampling interval 1/rate = " << 1.0 / s.record.rate << " s is longer than the run (duration "
          << s.duration << " s); nothing after t = 0 would be recorded";
      r_.Fail(node && node["rate"] ? node["rate"] : (node ? node : YAML::Node()), Path("record.rate"), msg.str());
    }
    const double steps = 1.0 / (s.record.rate * s.timestep);
    if (steps < 1 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
      std::ostringstream msg;
      msg << "the sampling interval 1/rate = " << 1.0 / s.record.rate << " s must be a whole number of timesteps ("
          << s.timestep << " s)";
      r_.Fail(node && node["rate"] ? node["rate"] : (node ? node : YAML::Node()), Path("record.rate"), msg.str());
    }
    r_.Located(node && node["site"] ? node["site"] : YAML::Node(), Path("record.site"), [&] {
      const RecordPoint point = RequireSiteOrBody(m, s.record.site);
      // the throw's end-effector objective (ocp/elastic_dynamics.h) and the virtual run's
      // recording read a site
      if (point.type != mjOBJ_SITE && !run_kind.empty()) {
        throw InputError("'" + s.record.site + "' is a body, not a site: a body is recorded in a free run only; " +
                         run_kind + " needs a site (add <site name=\"" + s.record.site + "\"/> to the body)");
      }
      return point;
    });
  }

 private:
  std::string Path(const std::string& key) const { return key + label_; }

  const YamlReader& r_;
  std::string label_;
};

}  // namespace

const std::vector<std::string>& VariantKeys() {
  static const std::vector<std::string> keys = {
      "description", "model",        "duration", "timestep", "integrator",      "gravity", "cancel_bias",
      "damping",     "model_actuators", "joints", "initial",      "stiffness", "record",  "metrics",         "expect",  "optimal_control",
      "robot",       "virtual",      "interactions", "render", "divergence", "motors"};
  return keys;
}

Scenario ParseVariant(const VariantContext& c, const YAML::Node& doc, Scenario s,
                      std::vector<std::string>* metric_names) {
  const YamlReader& r = c.r;
  const std::string label = s.variant == "default" ? "" : " (variant " + s.variant + ")";
  r.RejectUnknownKeys(doc, "", VariantKeys());
  const CoreKeys core(r, label);
  core.ParseTop(doc, c.dir, s);

  // the model without the damping first: a wrong damping count is the damping key's error
  std::vector<double> damping = std::move(s.damping);
  s.damping.clear();
  ModelPtr m = r.Located(doc["model"], "model" + label, [&] { return PrepareModel(s); });
  const std::vector<ScalarJoint> joints = r.Located(doc["model"], "model" + label, [&] { return ScalarJoints(m.get()); });
  std::vector<std::string> names;
  for (const ScalarJoint& j : joints) names.push_back(j.name);
  s.damping = std::move(damping);
  core.CheckDamping(doc, names, c.resolved, s);
  ApplyDamping(m.get(), s.damping);

  core.ParseInitial(doc["initial"], m.get(), names, s);
  core.ParseRecord(doc["record"], m.get(),
                   doc["optimal_control"] ? "a throw (optimal_control:)" : doc["virtual"] ? "a virtual run (virtual:)" : "", s);
  core.ParseJoints(doc["joints"], names, c.resolved, s);
  // the joints that take part are the law's too, unless it is a throw's (Eq. 12: every joint)
  const bool law_on_joints = !s.joints.empty() && !doc["optimal_control"];
  ParseStiffness(r, doc["stiffness"], label, m.get(), names, c.resolved, law_on_joints ? s.joints : names, s);
  if (doc["metrics"]) ParseMetrics(r, doc["metrics"], label, s);
  // the run kind: at most one section naming it (run_kind_sections.h)
  ParseRunKindSection({r, doc, label, m.get(), names, c.replay_dir}, s);
  if (s.joints.empty()) s.joints = s.stiffness.joints;    // after virtual: (its default active joints)
  ParseMotorsSection(r, doc, label, m.get(), names, s);                   // after the law and the run kind
  ParseRenderSection(r, doc, label, m.get(), c.variant_names, s);  // render: (after record:, for the trace site)
  if (doc["divergence"]) ParseDivergence(r, doc["divergence"], label, s);  // after the run kind is known
  if (doc["expect"]) ParseExpectations(r, doc["expect"], label, names, s);
  // last: a key's own error comes first, the start against the limits once all is known
  core.CheckInitialWithinLimits(doc, m.get(), s);
  if (metric_names) *metric_names = KnownMetricNames(names, s);
  return s;
}

}  // namespace xstiff
