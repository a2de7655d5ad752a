#include "scenario/stiffness_section.h"

#include <algorithm>

#include "common/errors.h"
#include "stiffness/law_registry.h"
#include "stiffness/model_custom_stiffness.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {
namespace {

const std::vector<std::string> kCommonKeys = {"law", "joints", "q_ref", "allow_indefinite"};

void Numbers(YAML::Emitter& out, const std::vector<double>& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << v;
  out << YAML::EndSeq;
}

// Reads each parameter of the law from the `stiffness:` mapping; a key not given keeps the
// struct's default, a required one must be given.
class ParamReader : public ParamVisitor {
 public:
  ParamReader(const YamlReader& r, const YAML::Node& node, std::string label, std::string law,
              std::vector<std::string> law_joints)
      : r_(r), node_(node), label_(std::move(label)), law_(std::move(law)), law_joints_(std::move(law_joints)) {}

  void Number(const char* key, double& value, const FieldInfo& info) override {
    if (Given(key, info)) value = info.positive ? r_.PositiveNumber(node_[key], Path(key)) : r_.Number(node_[key], Path(key));
  }
  void Flag(const char* key, bool& value, const FieldInfo& info) override {
    if (Given(key, info)) value = r_.Bool(node_[key], Path(key));
  }
  // a list (one value for all, or one per joint) or a map joint name → value (others 0)
  void JointValues(const char* key, std::vector<double>& values, const FieldInfo& info) override {
    if (!Given(key, info)) return;
    const YAML::Node& v = node_[key];
    values = v.IsMap() ? r_.JointValues(v, Path(key), law_joints_, std::vector<double>(law_joints_.size(), 0.0))
                       : r_.Numbers(v, Path(key));
  }
  void Matrix(const char* key, std::vector<std::vector<double>>& rows, const FieldInfo& info) override {
    if (!Given(key, info)) return;
    const YAML::Node& list = node_[key];
    if (!list.IsSequence()) r_.Fail(list, Path(key), "expected a list of rows");
    // counted before the rows are read: a list of aliased rows can be long
    if (list.size() != law_joints_.size()) {
      r_.Fail(list, Path(key), "expected " + std::to_string(law_joints_.size()) + " rows (one per joint: " +
                                   Join(law_joints_, ", ") + "), got " + std::to_string(list.size()));
    }
    rows.clear();
    for (size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsSequence()) r_.Fail(list[i], Path(key), "expected each row to be a list of numbers");
      rows.push_back(r_.Numbers(list[i], Path(key + ("[" + std::to_string(i) + "]"))));
    }
  }
  void ChoiceIndex(const char* key, std::size_t& index, const std::vector<std::string>& names,
                   const FieldInfo& info) override {
    if (!Given(key, info)) return;
    const std::string name = r_.Choice(node_[key], Path(key), names);
    index = std::find(names.begin(), names.end(), name) - names.begin();
  }

 private:
  std::string Path(const std::string& key) const { return "stiffness." + key + label_; }

  bool Given(const char* key, const FieldInfo& info) const {
    if (node_[key]) return true;
    if (info.required) {
      r_.Fail(node_, Path(key), "missing required key for law " + law_ +
                                    (*info.unit ? std::string(" (") + info.unit + ")" : ""));
    }
    return false;
  }

  const YamlReader& r_;
  const YAML::Node& node_;
  std::string label_, law_;
  std::vector<std::string> law_joints_;
};

class ParamWriter : public ParamVisitor {
 public:
  explicit ParamWriter(YAML::Emitter& out) : out_(out) {}
  void Number(const char* key, double& value, const FieldInfo&) override {
    out_ << YAML::Key << key << YAML::Value << value;
  }
  void Flag(const char* key, bool& value, const FieldInfo&) override { out_ << YAML::Key << key << YAML::Value << value; }
  void JointValues(const char* key, std::vector<double>& values, const FieldInfo&) override {
    out_ << YAML::Key << key << YAML::Value;
    Numbers(out_, values);
  }
  void Matrix(const char* key, std::vector<std::vector<double>>& rows, const FieldInfo&) override {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const std::vector<double>& row : rows) Numbers(out_, row);
    out_ << YAML::EndSeq;
  }
  void ChoiceIndex(const char* key, std::size_t& index, const std::vector<std::string>& names,
                   const FieldInfo&) override {
    out_ << YAML::Key << key << YAML::Value << names.at(index);
  }

 private:
  YAML::Emitter& out_;
};

}  // namespace

void ParseStiffness(const YamlReader& r, const YAML::Node& node, const std::string& label, const mjModel* m,
                    const std::vector<std::string>& names, bool resolved,
                    const std::vector<std::string>& default_joints, Scenario& s) {
  auto path = [&](const std::string& key) { return (key.empty() ? "stiffness" : "stiffness." + key) + label; };
  StiffnessSpec& spec = s.stiffness;
  // `joints:` chose a subset: the law acts on it, and a stiffness.joints may only repeat it
  const bool subset = default_joints != names;
  auto check_same = [&](const YAML::Node& at, const std::vector<std::string>& law_joints) {
    if (subset && !law_joints.empty() && law_joints != default_joints) {
      r.Fail(at, path("joints"), "the law's joints (" + Join(law_joints, ", ") + ") differ from the scenario's joints (" +
                                     Join(default_joints, ", ") + "); give the joints once, in `joints:`");
    }
  };
  if (!node) {
    // the model's <custom> xstiff_* fields are the default (model_custom_stiffness.h)
    const auto from_model = r.Located(YAML::Node(), path(""), [&] { return StiffnessFromModel(m); });
    if (!from_model) {
      r.Fail(YAML::Node(), path(""), "missing required key (use law: none for no spring), and the model has no <custom> xstiff_law");
    }
    spec = *from_model;
    check_same(YAML::Node(), spec.joints);
    if (subset) spec.joints = default_joints;
    const BuiltStiffness built = r.Located(YAML::Node(), path("") + " from the model's <custom> fields",
                                           [&] { return BuildStiffness(m, spec, s.initial.q, s.initial.qd); });
    if (s.metrics.omega_nominal == 0) s.metrics.omega_nominal = built.omega_nominal;
    return;
  }
  r.RequireMap(node, path(""));
  if (!node["law"]) r.Fail(node, path("law"), "missing required key; expected " + LawNames());
  spec.law = r.String(node["law"], path("law"));
  const LawEntry* entry = FindLaw(spec.law);
  if (!entry) r.Fail(node["law"], path("law"), "unknown law '" + spec.law + "'; expected " + LawNames());
  std::vector<std::string> allowed = kCommonKeys;
  for (const std::string& key : entry->keys()) allowed.push_back(key);
  r.RejectUnknownKeys(node, path(""), allowed);

  // the joints the law acts on (empty = all), which per-joint values are counted against
  std::vector<std::string> law_joints = default_joints;
  if (subset) spec.joints = default_joints;
  if (node["joints"]) {
    // `joints: []` (all joints) only as a resolved scenario's default written out
    const bool written_default = resolved && node["joints"].IsSequence() && node["joints"].size() == 0;
    if (!written_default) spec.joints = r.DistinctJointNames(node["joints"], path("joints"), names);
    check_same(node["joints"], spec.joints);
    if (!spec.joints.empty()) law_joints = spec.joints;
  }
  if (node["q_ref"]) {
    std::vector<double> defaults;
    for (const std::string& j : law_joints) {
      defaults.push_back(s.initial.q[std::find(names.begin(), names.end(), j) - names.begin()]);
    }
    // an empty list is the default written out (the initial q)
    if (!node["q_ref"].IsSequence() || node["q_ref"].size() > 0) {
      spec.q_ref = r.JointValues(node["q_ref"], path("q_ref"), law_joints, defaults);
    }
  }
  if (node["allow_indefinite"]) spec.allow_indefinite = r.Bool(node["allow_indefinite"], path("allow_indefinite"));
  spec.params = entry->defaults;
  ParamReader reader(r, node, label, spec.law, law_joints);
  spec.params.VisitFields(reader);

  // build once here so that a bad K fails at load, before any output exists
  const BuiltStiffness built = r.Located(node, path(""), [&] { return BuildStiffness(m, spec, s.initial.q, s.initial.qd); });
  if (s.metrics.omega_nominal == 0) s.metrics.omega_nominal = built.omega_nominal;
}

void WriteStiffness(YAML::Emitter& out, const StiffnessSpec& spec) {
  out << YAML::Key << "stiffness" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "law" << YAML::Value << spec.law;
  out << YAML::Key << "joints" << YAML::Value << YAML::Flow << spec.joints;
  out << YAML::Key << "q_ref" << YAML::Value;
  Numbers(out, spec.q_ref);
  out << YAML::Key << "allow_indefinite" << YAML::Value << spec.allow_indefinite;
  // a copy to walk: the visitor takes its fields by reference, the writer changes none
  const LawEntry* entry = FindLaw(spec.law);
  LawParams params = !spec.params.empty() || !entry ? spec.params : entry->defaults;
  ParamWriter writer(out);
  params.VisitFields(writer);
  out << YAML::EndMap;
}

}  // namespace xstiff
