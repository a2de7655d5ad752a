#include "scenario/sweep_section.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <regex>

#include "scenario/folder_names.h"

namespace xstiff {
namespace {

struct PathStep {
  std::string key;  // a mapping key, or
  int index = -1;   // an index into a list
};

std::vector<PathStep> ParsePath(const YamlReader& r, const YAML::Node& where, const std::string& path,
                                const std::vector<std::string>& top_keys) {
  static const std::regex segment(R"(([A-Za-z_][A-Za-z0-9_]*)((\[[0-9]+\])*))");
  static const std::regex index(R"(\[([0-9]+)\])");
  std::vector<PathStep> steps;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t dot = std::min(path.find('.', start), path.size());
    const std::string part = path.substr(start, dot - start);
    std::smatch m;
    if (!std::regex_match(part, m, segment)) {
      r.Fail(where, "sweep", "bad key path '" + path + "'; expected keys joined by '.', with [i] for list entries");
    }
    steps.push_back({m[1].str(), -1});
    const std::string indices = m[2].str();
    for (auto it = std::sregex_iterator(indices.begin(), indices.end(), index); it != std::sregex_iterator(); ++it) {
      steps.push_back({"", std::stoi((*it)[1].str())});
    }
    start = dot + 1;
  }
  if (std::find(top_keys.begin(), top_keys.end(), steps.front().key) == top_keys.end()) {
    r.Fail(where, "sweep", "key path '" + path + "' does not start with a scenario key; expected one of: " +
                               Join(top_keys, ", "));
  }
  return steps;
}

double NumberOrNaN(const YAML::Node& value) {
  if (!value.IsScalar()) return std::nan("");
  const std::string& text = value.Scalar();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(v) ? v : std::nan("");
}

SweepAxisNodes ParseAxis(const YamlReader& r, const YAML::Node& key, const YAML::Node& spec,
                         const std::vector<std::string>& variants, const std::vector<std::string>& top_keys) {
  static const std::regex safe("[A-Za-z0-9_.+-]+");  // labels name output folders
  const std::string name = r.String(key, "sweep");
  const std::string path = "sweep." + name;
  SweepAxisNodes axis;
  const bool short_form = spec.IsSequence();  // the key is the path
  if (short_form) {
    ParsePath(r, key, name, top_keys);
    axis.paths[""] = name;
    axis.axis.name = name.substr(name.find_last_of('.') + 1);
    axis.axis.name = axis.axis.name.substr(0, axis.axis.name.find('['));
  } else {
    if (!spec.IsMap()) r.Fail(spec, path, "expected a list of values, or a mapping with values, set and labels");
    r.RejectUnknownKeys(spec, path, {"values", "set", "labels"});
    if (!std::regex_match(name, std::regex("[A-Za-z0-9_]+"))) {
      r.Fail(key, path, "expected an axis name of letters, digits and '_' (it is part of run names)");
    }
    axis.axis.name = name;
    if (!spec["values"]) r.Fail(spec, path + ".values", "missing required key: the list of values");
    if (!spec["set"]) r.Fail(spec, path + ".set", "missing required key: the key path the values go to");
    const YAML::Node set = spec["set"];
    if (set.IsScalar()) {
      ParsePath(r, set, set.Scalar(), top_keys);
      axis.paths[""] = set.Scalar();
    } else {
      r.RejectUnknownKeys(set, path + ".set", variants);
      for (const std::string& v : variants) {
        if (!set[v]) r.Fail(set, path + ".set", "no key path for variant '" + v + "'; give one per variant, or one for all");
        ParsePath(r, set[v], r.String(set[v], path + ".set." + v), top_keys);
        axis.paths[v] = set[v].Scalar();
      }
    }
  }
  // yaml-cpp handles are references: initialised once here, never assigned (assignment would
  // rebind the node they share with the document)
  const YAML::Node values = short_form ? spec : spec["values"];
  const YAML::Node labels = short_form ? YAML::Node(YAML::NodeType::Undefined) : spec["labels"];
  if (!values.IsSequence() || values.size() == 0) r.Fail(values, path + ".values", "expected a non-empty list of values");
  if (labels && (!labels.IsSequence() || labels.size() != values.size())) {
    r.Fail(labels, path + ".labels", "expected one label per value (" + std::to_string(values.size()) + ")");
  }
  for (size_t i = 0; i < values.size(); ++i) {
    const YAML::Node& label_node = labels ? labels[i] : values[i];
    if (!label_node.IsScalar() || !std::regex_match(label_node.Scalar(), safe)) {
      r.Fail(label_node, path + (labels ? ".labels" : ".values"),
             labels ? "expected a label of letters, digits, '_', '.', '+' or '-' (it names output folders)"
                    : "this value cannot name an output folder; give the axis labels: (long form)");
    }
    const std::string label = label_node.Scalar();
    if (label.size() > kMaxFolderNameBytes) {
      r.Fail(label_node, path + (labels ? ".labels" : ".values"),
             "the label is " + std::to_string(label.size()) + " bytes long; at most " +
                 std::to_string(kMaxFolderNameBytes) + " (it is part of an output folder's name)");
    }
    if (std::find(axis.axis.labels.begin(), axis.axis.labels.end(), label) != axis.axis.labels.end()) {
      r.Fail(label_node, path, "label '" + label + "' appears twice; every grid point needs its own name");
    }
    axis.axis.labels.push_back(label);
    axis.axis.values.push_back(NumberOrNaN(values[i]));
    axis.values.push_back(values[i]);
  }
  return axis;
}

YAML::Node Set(const YamlReader& r, const YAML::Node& node, const std::vector<PathStep>& steps, size_t i,
               const YAML::Node& value, const YAML::Node& where, const std::string& path) {
  if (i == steps.size()) return value;
  const PathStep& step = steps[i];
  if (step.index < 0) {
    if (node && !node.IsNull() && !node.IsMap()) r.Fail(where, "sweep", "'" + path + "' goes through a value that is not a mapping");
    YAML::Node out(YAML::NodeType::Map);
    r.NoteOrigin(out, where);  // errors about the changed mapping: the sweep value that changed it
    std::optional<YAML::Node> key, child;  // the path's entry, if the mapping has it
    if (node && node.IsMap()) {
      for (const auto& item : node) {
        if (item.first.Scalar() == step.key) {
          key.emplace(item.first);  // keeps its line and column for errors
          child.emplace(item.second);
        } else {
          out.force_insert(item.first, item.second);
        }
      }
    }
    YAML::Node new_key(step.key);
    r.NoteOrigin(new_key, where);  // a key the sweep adds is at the sweep value
    out.force_insert(key ? *key : new_key,
                     Set(r, child ? *child : YAML::Node(YAML::NodeType::Undefined), steps, i + 1, value, where, path));
    return out;
  }
  if (!node || !node.IsSequence()) r.Fail(where, "sweep", "'" + path + "' indexes a value that is not a list");
  if (static_cast<size_t>(step.index) >= node.size()) {
    r.Fail(where, "sweep", "'" + path + "': index " + std::to_string(step.index) + " is out of range; the list has " +
                               std::to_string(node.size()) + " entries");
  }
  YAML::Node out(YAML::NodeType::Sequence);
  r.NoteOrigin(out, node);
  for (size_t k = 0; k < node.size(); ++k) {
    out.push_back(static_cast<int>(k) == step.index ? Set(r, node[k], steps, i + 1, value, where, path) : node[k]);
  }
  return out;
}

}  // namespace

const std::string& SweepAxisNodes::PathFor(const std::string& variant) const {
  const auto it = paths.find(variant);
  return it != paths.end() ? it->second : paths.at("");
}

std::vector<SweepAxisNodes> ParseSweepSection(const YamlReader& r, const YAML::Node& node,
                                              const std::vector<std::string>& variants,
                                              const std::vector<std::string>& top_keys) {
  r.RequireMap(node, "sweep");
  if (node.size() == 0) r.Fail(node, "sweep", "expected at least one axis");
  std::vector<SweepAxisNodes> axes;
  size_t runs = variants.size();
  for (const auto& item : node) {
    axes.push_back(ParseAxis(r, item.first, item.second, variants, top_keys));
    for (size_t a = 0; a + 1 < axes.size(); ++a) {
      if (axes[a].axis.name == axes.back().axis.name) {
        r.Fail(item.first, "sweep", "two axes are named '" + axes.back().axis.name + "'; use the long form to name them apart");
      }
    }
    runs *= axes.back().values.size();
    if (runs > kMaxRuns) {
      r.Fail(item.first, "sweep", "the grid expands to more than " + std::to_string(kMaxRuns) +
                                      " runs; split it over several files (and --shard)");
    }
  }
  return axes;
}

std::vector<std::vector<size_t>> SweepGrid(const std::vector<SweepAxisNodes>& axes) {
  std::vector<std::vector<size_t>> points = {{}};
  for (const SweepAxisNodes& axis : axes) {
    std::vector<std::vector<size_t>> next;
    for (const auto& point : points) {
      for (size_t v = 0; v < axis.values.size(); ++v) {
        next.push_back(point);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

YAML::Node WithValueAt(const YamlReader& r, const YAML::Node& doc, const std::string& path,
                       const YAML::Node& value, const YAML::Node& where) {
  // the path was checked against the scenario keys at parse time
  std::vector<PathStep> steps = ParsePath(r, where, path, {path.substr(0, path.find_first_of(".["))});
  return Set(r, doc, steps, 0, value, where, path);
}

}  // namespace xstiff
