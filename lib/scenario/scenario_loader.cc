// Parses a scenario file, merges each variant over the base, and validates the result against
// the model: the one place where YAML becomes a Scenario.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/errors.h"
#include "metrics/metric_names.h"
#include "scenario/scenario.h"
#include "scenario/optimal_control_section.h"
#include "scenario/virtual_coupling_section.h"
#include "scenario/report_section.h"
#include "scenario/render_section.h"
#include "scenario/scenario_model.h"
#include "scenario/sweep_section.h"
#include "scenario/yaml_reader.h"
#include "stiffness/law_registry.h"
#include "stiffness/model_custom_stiffness.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kVariantKeys = {"description", "model",   "duration", "timestep", "integrator",
                                               "gravity",     "cancel_bias", "damping", "initial", "stiffness",
                                               "record",      "metrics", "expect", "optimal_control",
                                               "robot", "virtual", "interactions", "render",
                                               "divergence"};
const std::vector<std::string> kStiffnessCommonKeys = {"law", "joints", "q_ref", "allow_indefinite"};
constexpr double kMaxSteps = 2e8;  // ~ a few minutes of stepping: beyond that a timestep is a typo

std::vector<std::string> TopKeys() {
  std::vector<std::string> keys = {"name", "variants", "sweep", "report"};
  keys.insert(keys.end(), kVariantKeys.begin(), kVariantKeys.end());
  return keys;
}

// Scenarios nest a few levels; yaml-cpp stops text nested 2000 deep, but an alias inside its
// own anchor (`&a {x: *a}`) is a cycle, endlessly deep, and merging two would never end.
constexpr int kMaxMergeDepth = 64;

// Deep merge of variant `over` onto `base`. A mapping that sets `law` replaces the base
// mapping whole: a different law has different keys. Nodes are shared, not cloned, so every
// value keeps its line and column. path: the variant's, for the error.
YAML::Node Merge(const YamlReader& r, const YAML::Node& base, const YAML::Node& over, const std::string& path,
                 int depth = 0) {
  if (!base.IsMap() || !over.IsMap() || over["law"]) return over;
  if (depth == kMaxMergeDepth) {
    r.Fail(over, path, "nested more than " + std::to_string(kMaxMergeDepth) +
                           " levels deep where merged over the base; does an alias (*name) refer to its own anchor?");
  }
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& item : base) {
    const std::string key = item.first.Scalar();
    out[key] = over[key] ? Merge(r, item.second, over[key], path, depth + 1) : item.second;
  }
  for (const auto& item : over) {
    if (!base[item.first.Scalar()]) out[item.first.Scalar()] = item.second;
  }
  return out;
}

// `doc` with the values of grid point `point` from axis `a` on. Built by returning new
// handles, never by assigning one: a yaml-cpp assignment rebinds the node shared with `doc`.
YAML::Node DocumentAt(const YamlReader& r, const YAML::Node& doc, const std::string& variant,
                      const std::vector<SweepAxisNodes>& axes, const std::vector<size_t>& point, size_t a) {
  if (a == axes.size()) return doc;
  const YAML::Node& value = axes[a].values[point[a]];
  return DocumentAt(r, WithValueAt(r, doc, axes[a].PathFor(variant), value, value), variant, axes, point, a + 1);
}

class ScenarioParser {
 public:
  ScenarioParser(const YamlReader& r, std::string dir, std::vector<std::string> variant_names)
      : r_(r), dir_(std::move(dir)), variant_names_(std::move(variant_names)) {}

  Scenario Parse(const YAML::Node& doc, Scenario s) {
    const std::string suffix = s.variant == "default" ? "" : " (variant " + s.variant + ")";
    label_ = suffix;
    r_.RejectUnknownKeys(doc, "", kVariantKeys);
    if (doc["description"]) s.description = r_.String(doc["description"], Path("description"));

    if (!doc["model"]) r_.Fail(doc, Path("model"), "missing required key: the MJCF model file");
    const std::string model = r_.String(doc["model"], Path("model"));
    s.model = fs::path(model).is_absolute() ? model : (fs::path(dir_) / model).lexically_normal().string();

    if (doc["duration"]) s.duration = r_.PositiveNumber(doc["duration"], Path("duration"));
    if (doc["timestep"]) s.timestep = r_.PositiveNumber(doc["timestep"], Path("timestep"));
    if (s.timestep > s.duration) r_.Fail(doc["timestep"], Path("timestep"), "timestep is longer than the duration");
    if (s.duration / s.timestep > kMaxSteps) {
      r_.Fail(doc["timestep"] ? doc["timestep"] : doc, Path("timestep"),
              "duration / timestep exceeds " + std::to_string(static_cast<long>(kMaxSteps)) + " steps");
    }
    if (doc["integrator"]) {
      const std::string name = r_.Choice(doc["integrator"], Path("integrator"), {"RK4", "Euler", "implicit"});
      s.integrator = name == "RK4" ? Integrator::kRK4 : name == "Euler" ? Integrator::kEuler : Integrator::kImplicit;
    }
    if (doc["gravity"]) s.gravity = r_.Bool(doc["gravity"], Path("gravity"));
    if (doc["cancel_bias"]) s.cancel_bias = r_.Bool(doc["cancel_bias"], Path("cancel_bias"));
    if (doc["damping"]) {
      s.damping = r_.Numbers(doc["damping"], Path("damping"));
      for (double c : s.damping) {
        if (c < 0) r_.Fail(doc["damping"], Path("damping"), "expected damping >= 0 (N·m·s/rad)");
      }
    }

    ModelPtr m = WithLocation(doc["model"], Path("model"), [&] { return PrepareModel(s); });
    const std::vector<ScalarJoint> joints = WithLocation(doc["model"], Path("model"), [&] { return ScalarJoints(m.get()); });
    std::vector<std::string> names;
    for (const ScalarJoint& j : joints) names.push_back(j.name);

    ParseInitial(doc["initial"], m.get(), names, s);
    ParseRecord(doc["record"], m.get(), s);
    ParseStiffness(doc["stiffness"], m.get(), names, s);
    if (doc["metrics"]) ParseMetrics(doc["metrics"], s);
    if (doc["optimal_control"] && doc["virtual"]) {
      r_.Fail(doc["virtual"], Path("virtual"),
              "a scenario runs one kind of run: optimal_control (a throw) or virtual (the coupled robot), not both; "
              "put them in separate scenario files");
    }
    if (doc["optimal_control"]) ParseOptimalControl(r_, doc["optimal_control"], label_, m.get(), names, s);
    ParseVirtualCoupling(r_, doc, label_, m.get(), names, s);  // robot:, virtual:, interactions:
    ParseRenderSection(r_, doc, label_, m.get(), variant_names_, s);  // render: (after record:, for the trace site)
    if (doc["divergence"]) ParseDivergence(doc["divergence"], s);  // after the run kind is known
    if (doc["expect"]) ParseExpectations(doc["expect"], names, s);
    return s;
  }

 private:
  std::string Path(const std::string& key) const { return key + label_; }

  template <typename F>
  auto WithLocation(const YAML::Node& node, const std::string& path, F&& f) -> decltype(f()) {
    try {
      return f();
    } catch (const InputError& e) {
      r_.Fail(node, path, e.what());
    }
  }

  void ParseInitial(const YAML::Node& node, const mjModel* m, const std::vector<std::string>& names, Scenario& s) {
    s.initial.q.assign(m->qpos0, m->qpos0 + m->nq);
    s.initial.qd.assign(m->nv, 0.0);
    if (!node) return;
    r_.RejectUnknownKeys(node, Path("initial"), {"q", "qd"});
    if (node["q"]) s.initial.q = r_.JointValues(node["q"], Path("initial.q"), names, s.initial.q);
    if (node["qd"]) s.initial.qd = r_.JointValues(node["qd"], Path("initial.qd"), names, s.initial.qd);
  }

  void ParseRecord(const YAML::Node& node, const mjModel* m, Scenario& s) {
    if (node) {
      r_.RejectUnknownKeys(node, Path("record"), {"rate", "site"});
      if (node["rate"]) s.record.rate = r_.PositiveNumber(node["rate"], Path("record.rate"));
      if (node["site"]) s.record.site = r_.String(node["site"], Path("record.site"));
    }
    const double steps = 1.0 / (s.record.rate * s.timestep);
    if (steps < 1 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
      std::ostringstream msg;
      msg << "the sampling interval 1/rate = " << 1.0 / s.record.rate << " s must be a whole number of timesteps ("
          << s.timestep << " s)";
      r_.Fail(node && node["rate"] ? node["rate"] : (node ? node : YAML::Node()), Path("record.rate"), msg.str());
    }
    WithLocation(node && node["site"] ? node["site"] : YAML::Node(), Path("record.site"),
                 [&] { return RequireSite(m, s.record.site); });
  }

  void ParseStiffness(const YAML::Node& node, const mjModel* m, const std::vector<std::string>& names, Scenario& s) {
    if (!node) {
      // the model's <custom> xstiff_* fields are the default (model_custom_stiffness.h)
      const auto from_model = WithLocation(YAML::Node(), Path("stiffness"), [&] { return StiffnessFromModel(m); });
      if (!from_model) {
        r_.Fail(YAML::Node(), Path("stiffness"),
                "missing required key (use law: none for no spring), and the model has no <custom> xstiff_law");
      }
      s.stiffness = *from_model;
      const BuiltStiffness built = WithLocation(YAML::Node(), Path("stiffness") + " from the model's <custom> fields",
                                                [&] { return BuildStiffness(m, s.stiffness, s.initial.q); });
      if (s.metrics.omega_nominal == 0) s.metrics.omega_nominal = built.omega_nominal;
      return;
    }
    r_.RequireMap(node, Path("stiffness"));
    if (!node["law"]) r_.Fail(node, Path("stiffness.law"), "missing required key; expected " + LawNames());
    StiffnessSpec& spec = s.stiffness;
    spec.law = r_.String(node["law"], Path("stiffness.law"));
    const LawEntry* entry = FindLaw(spec.law);
    if (!entry) r_.Fail(node["law"], Path("stiffness.law"), "unknown law '" + spec.law + "'; expected " + LawNames());
    std::vector<std::string> allowed = kStiffnessCommonKeys;
    allowed.insert(allowed.end(), entry->keys.begin(), entry->keys.end());
    r_.RejectUnknownKeys(node, Path("stiffness"), allowed);

    std::vector<std::string> law_joints = names;
    if (node["joints"]) {
      spec.joints = r_.Strings(node["joints"], Path("stiffness.joints"));
      for (size_t i = 0; i < spec.joints.size(); ++i) {
        if (std::find(names.begin(), names.end(), spec.joints[i]) == names.end()) {
          r_.Fail(node["joints"][i], Path("stiffness.joints"),
                  "unknown joint '" + spec.joints[i] + "'; expected one of: " + Join(names, ", "));
        }
      }
      law_joints = spec.joints;
    }
    if (node["q_ref"]) {
      std::vector<double> defaults;
      for (const std::string& j : law_joints) {
        defaults.push_back(s.initial.q[std::find(names.begin(), names.end(), j) - names.begin()]);
      }
      spec.q_ref = r_.JointValues(node["q_ref"], Path("stiffness.q_ref"), law_joints, defaults);
    }
    if (node["allow_indefinite"]) spec.allow_indefinite = r_.Bool(node["allow_indefinite"], Path("stiffness.allow_indefinite"));
    if (node["k"]) {
      spec.k = node["k"].IsMap() ? r_.JointValues(node["k"], Path("stiffness.k"), law_joints,
                                                  std::vector<double>(law_joints.size(), 0.0))
                                 : r_.Numbers(node["k"], Path("stiffness.k"));
    }
    if (spec.law == "diagonal" && !node["k"]) r_.Fail(node, Path("stiffness.k"), "missing required key for law diagonal (N·m/rad)");
    if (node["lambda"]) spec.lambda = r_.PositiveNumber(node["lambda"], Path("stiffness.lambda"));
    if (spec.law == "scaled_inertia" && !node["lambda"]) r_.Fail(node, Path("stiffness.lambda"), "missing required key for law scaled_inertia (1/s²)");
    if (node["mode"]) spec.mode = r_.Choice(node["mode"], Path("stiffness.mode"), {"fixed", "configuration"});
    if (node["gravity_aware"]) spec.gravity_aware = r_.Bool(node["gravity_aware"], Path("stiffness.gravity_aware"));
    if (node["K"]) {
      const YAML::Node& rows = node["K"];
      if (!rows.IsSequence()) r_.Fail(rows, Path("stiffness.K"), "expected a list of rows");
      for (size_t i = 0; i < rows.size(); ++i) {
        if (!rows[i].IsSequence()) r_.Fail(rows[i], Path("stiffness.K"), "expected each row to be a list of numbers");
        spec.matrix.push_back(r_.Numbers(rows[i], Path("stiffness.K[" + std::to_string(i) + "]")));
      }
    }
    if (spec.law == "matrix" && !node["K"]) r_.Fail(node, Path("stiffness.K"), "missing required key for law matrix");

    // build once here so that a bad K fails at load, before any output exists
    BuiltStiffness built = WithLocation(node, Path("stiffness"), [&] { return BuildStiffness(m, spec, s.initial.q); });
    if (s.metrics.omega_nominal == 0) s.metrics.omega_nominal = built.omega_nominal;
  }

  void ParseMetrics(const YAML::Node& node, Scenario& s) {
    r_.RejectUnknownKeys(node, Path("metrics"), {"omega_nominal", "skip"});
    if (node["omega_nominal"]) s.metrics.omega_nominal = r_.PositiveNumber(node["omega_nominal"], Path("metrics.omega_nominal"));
    if (node["skip"]) s.metrics.skip = r_.NonNegativeNumber(node["skip"], Path("metrics.skip"));
    if (s.metrics.skip >= s.duration) r_.Fail(node["skip"], Path("metrics.skip"), "must be shorter than the duration");
  }

  void ParseDivergence(const YAML::Node& node, Scenario& s) {
    if (!std::holds_alternative<FreeSimulationSpec>(s.kind)) {
      r_.Fail(node, Path("divergence"),
              "only for free simulations: optimal_control and robot runs are driven by motors that add energy, "
              "so only a non-finite state, MuJoCo's bad-qacc warning (and the robot's limits) stop them");
    }
    r_.RejectUnknownKeys(node, Path("divergence"), {"energy_growth"});
    if (node["energy_growth"]) {
      s.divergence.energy_growth = r_.NonNegativeNumber(node["energy_growth"], Path("divergence.energy_growth"));
    }
  }

  void ParseExpectations(const YAML::Node& node, const std::vector<std::string>& joints, Scenario& s) {
    r_.RequireMap(node, Path("expect"));
    std::vector<std::string> known = MetricNames(joints);
    if (s.optimal_control()) for (const std::string& name : ThrowMetricNames(joints)) known.push_back(name);
    if (s.virtual_coupling()) for (const std::string& name : VirtualCouplingMetricNames(s.stiffness.joints)) known.push_back(name);
    for (const auto& item : node) {
      const std::string metric = r_.String(item.first, Path("expect"));
      const std::string path = Path("expect." + metric);
      if (std::find(known.begin(), known.end(), metric) == known.end()) {
        r_.Fail(item.first, path, "unknown metric; expected one of: " + Join(known, ", "));
      }
      r_.RejectUnknownKeys(item.second, path, {"min", "max"});
      Expectation e;
      e.metric = metric;
      e.location = r_.Where(item.first);
      if (item.second["min"]) e.min = r_.Number(item.second["min"], path + ".min");
      if (item.second["max"]) e.max = r_.Number(item.second["max"], path + ".max");
      if (!e.min && !e.max) r_.Fail(item.second, path, "expected min, max or both");
      if (e.min && e.max && *e.min > *e.max) r_.Fail(item.second, path, "min is greater than max");
      s.expect.push_back(e);
    }
  }

  const YamlReader& r_;
  std::string dir_;
  std::vector<std::string> variant_names_;  // the file's, in file order, for render.compare
  std::string label_;
};

// a hand-written scenario is a few kB; megabytes mean a wrong file, and would be copied into
// every output's provenance
constexpr std::uintmax_t kMaxBytes = 1 << 20;

void RejectOversized(const std::string& path, std::uintmax_t size) {
  if (size > kMaxBytes) {
    throw InputError(path + ": the scenario file is " + std::to_string(size) + " bytes; the limit is 1 MiB");
  }
}

std::string ReadFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": scenario file not found");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a scenario YAML file");
  // checked before reading, so a huge file is never read into memory
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec) RejectOversized(path, size);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the scenario file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

std::string HashHex(const std::string& bytes) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

const char* IntegratorName(Integrator integrator) {
  switch (integrator) {
    case Integrator::kEuler: return "Euler";
    case Integrator::kRK4: return "RK4";
    case Integrator::kImplicit: return "implicit";
  }
  return "?";
}

ScenarioFile LoadScenarioFile(const std::string& path) { return LoadScenarioText(ReadFile(path), path); }

ScenarioFile LoadScenarioText(const std::string& bytes, const std::string& path) {
  RejectOversized(path, bytes.size());  // again here: text may not come from a file
  YamlReader r(path);
  YAML::Node root;
  try {
    root = YAML::Load(bytes);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file"
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: nested too deeply for the YAML parser");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(path + ": the scenario file is empty");
  r.RejectUnknownKeys(root, "", TopKeys());

  ScenarioFile file;
  file.path = path;
  file.hash = HashHex(bytes);
  file.name = root["name"] ? r.String(root["name"], "name") : fs::path(path).stem().string();
  const std::regex safe_name("[A-Za-z0-9_.-]+");
  if (!std::regex_match(file.name, safe_name)) {
    r.Fail(root["name"], "name", "expected letters, digits, '_', '-' or '.' (it names the output folder)");
  }

  YAML::Node base(YAML::NodeType::Map);
  for (const auto& item : root) {
    const std::string key = item.first.Scalar();
    if (key != "name" && key != "variants" && key != "sweep" && key != "report") base[key] = item.second;
  }
  // from the parsed root, never by reading `path` again: the bytes may not be that file's
  std::vector<std::string> variant_names = {"default"};
  if (root["variants"] && root["variants"].IsMap()) {
    variant_names.clear();
    for (const auto& item : root["variants"]) variant_names.push_back(item.first.Scalar());
  }
  ScenarioParser parser(r, fs::path(path).parent_path().string(), variant_names);
  Scenario defaults;
  defaults.name = file.name;
  defaults.source_file = path;
  defaults.source_hash = file.hash;

  // the variants as written: (name, document merged over the base)
  std::vector<std::pair<std::string, YAML::Node>> documents;
  const YAML::Node variants = root["variants"];
  if (!variants) {
    documents.emplace_back("default", base);
  } else {
    r.RequireMap(variants, "variants");
    if (variants.size() == 0) r.Fail(variants, "variants", "expected at least one variant");
    for (const auto& item : variants) {
      const std::string name = r.String(item.first, "variants");
      if (!std::regex_match(name, safe_name)) {
        r.Fail(item.first, "variants." + name, "expected letters, digits, '_', '-' or '.' (it names the output folder)");
      }
      if (!item.second.IsNull()) r.RejectUnknownKeys(item.second, "variants." + name, kVariantKeys);
      documents.emplace_back(name, item.second.IsNull() ? base : Merge(r, base, item.second, "variants." + name));
    }
  }
  for (const auto& [name, doc] : documents) file.base_variants.push_back(name);

  std::vector<SweepAxisNodes> axes;
  if (root["sweep"]) axes = ParseSweepSection(r, root["sweep"], file.base_variants, kVariantKeys);
  for (const SweepAxisNodes& axis : axes) file.sweep.push_back(axis.axis);
  const std::vector<std::vector<size_t>> grid = SweepGrid(axes);  // one empty point without a sweep
  for (const auto& [name, doc] : documents) {
    for (const std::vector<size_t>& point : grid) {
      Scenario s = defaults;
      s.base_variant = name;
      for (size_t a = 0; a < axes.size(); ++a) {
        s.sweep.push_back({axes[a].axis.name, axes[a].axis.labels[point[a]], axes[a].axis.values[point[a]]});
      }
      s.variant = s.sweep.empty() ? name : SweepRunName(name, SweepPointLabel(s.sweep));
      file.variants.push_back(parser.Parse(DocumentAt(r, doc, name, axes, point, 0), s));
    }
  }
  if (root["report"]) file.report = ParseReportSection(r, root["report"], file);
  return file;
}

}  // namespace xstiff
