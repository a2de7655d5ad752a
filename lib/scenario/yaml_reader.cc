#include "scenario/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <regex>

#include "common/errors.h"

namespace xstiff {

std::string YamlReader::Where(const YAML::Node& node) const {
  if (!node.IsDefined()) return file_;  // a missing key: Mark() would throw InvalidNode
  YAML::Mark mark = node.Mark();
  // a built node: the place of what it stands for (origins are older than what they made)
  YAML::Node at = node;
  for (auto it = origins_.rbegin(); mark.is_null() && it != origins_.rend(); ++it) {
    if (it->first.is(at)) {
      at = it->second;
      mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
    }
  }
  if (node.IsNull()) {
    const auto key = null_keys_.find({mark.line, mark.column});
    if (key != null_keys_.end()) mark = key->second;
  }
  if (mark.line < 0) return file_;
  return file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

void YamlReader::NoteNullValue(const YAML::Node& value, const YAML::Node& key) {
  const YAML::Mark mark = value.Mark();
  if (!mark.is_null()) null_keys_.emplace(std::make_pair(mark.line, mark.column), key.Mark());
}

void YamlReader::NoteOrigin(const YAML::Node& made, const YAML::Node& origin) const {
  if (origin.IsDefined()) origins_.emplace_back(made, origin);
}

void YamlReader::Fail(const YAML::Node& node, const std::string& path, const std::string& message) const {
  throw InputError(Where(node) + ": " + (path.empty() ? "" : path + ": ") + message);
}

YAML::Node YamlReader::KeyOf(const YAML::Node& map, const std::string& key) const {
  if (map.IsMap()) {
    for (const auto& item : map) {
      if (item.first.IsScalar() && item.first.Scalar() == key) return item.first;
    }
  }
  return map[key];
}

void YamlReader::RequireMap(const YAML::Node& node, const std::string& path) const {
  if (!node.IsMap()) Fail(node, path, "expected a mapping of keys to values");
}

void YamlReader::RejectUnknownKeys(const YAML::Node& map, const std::string& path,
                                   const std::vector<std::string>& allowed) const {
  RequireMap(map, path);
  for (const auto& item : map) {
    if (!item.first.IsScalar()) Fail(item.first, path, "keys must be plain names");
    const std::string key = item.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      Fail(item.first, path.empty() ? key : path + "." + key,
           "unknown key; expected one of: " + Join(allowed, ", "));
    }
  }
}

double YamlReader::Number(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) Fail(node, path, "expected a number");
  const std::string text = node.Scalar();
  static const std::regex yaml_special(R"([-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
  if (std::regex_match(text, yaml_special)) Fail(node, path, "expected a finite number, got '" + text + "'");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    Fail(node, path, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(value)) Fail(node, path, "expected a finite number, got '" + text + "'");
  return value;
}

double YamlReader::PositiveNumber(const YAML::Node& node, const std::string& path) const {
  const double value = Number(node, path);
  if (!(value > 0)) Fail(node, path, "expected a positive number, got " + node.Scalar());
  return value;
}

double YamlReader::NonNegativeNumber(const YAML::Node& node, const std::string& path) const {
  const double value = Number(node, path);
  if (value < 0) Fail(node, path, "expected a number >= 0, got " + node.Scalar());
  return value;
}

bool YamlReader::Bool(const YAML::Node& node, const std::string& path) const {
  if (node.IsScalar()) {
    const std::string text = node.Scalar();
    if (text == "true") return true;
    if (text == "false") return false;
  }
  Fail(node, path, "expected true or false");
}

std::string YamlReader::String(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) Fail(node, path, "expected a string");
  return node.Scalar();
}

std::string YamlReader::Name(const YAML::Node& node, const std::string& path) const {
  const std::string name = String(node, path);
  if (name.empty()) Fail(node, path, "expected a name, got an empty string");
  return name;
}

std::string YamlReader::Choice(const YAML::Node& node, const std::string& path,
                               const std::vector<std::string>& choices) const {
  const std::string value = String(node, path);
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    Fail(node, path, "expected one of " + Join(choices, " | ") + ", got '" + value + "'");
  }
  return value;
}

std::vector<double> YamlReader::Numbers(const YAML::Node& node, const std::string& path) const {
  if (node.IsScalar()) return {Number(node, path)};
  if (!node.IsSequence()) Fail(node, path, "expected a number or a list of numbers");
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) values.push_back(Number(node[i], path + "[" + std::to_string(i) + "]"));
  return values;
}

std::vector<std::string> YamlReader::Strings(const YAML::Node& node, const std::string& path) const {
  if (!node.IsSequence()) Fail(node, path, "expected a list of names");
  std::vector<std::string> values;
  for (size_t i = 0; i < node.size(); ++i) values.push_back(String(node[i], path + "[" + std::to_string(i) + "]"));
  return values;
}

std::vector<std::string> YamlReader::DistinctJointNames(const YAML::Node& node, const std::string& path,
                                                        const std::vector<std::string>& joints) const {
  std::vector<std::string> names = DistinctNames(node, path);
  for (size_t i = 0; i < names.size(); ++i) {
    if (std::find(joints.begin(), joints.end(), names[i]) == joints.end()) {
      Fail(node[i], path, "unknown joint '" + names[i] + "'; expected one of: " + Join(joints, ", "));
    }
  }
  return names;
}

std::vector<std::string> YamlReader::DistinctNames(const YAML::Node& node, const std::string& path) const {
  if (!node.IsSequence()) Fail(node, path, "expected a list of names");
  if (node.size() == 0) Fail(node, path, "expected at least one name; leave the key out for the default");
  std::vector<std::string> names;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string name = Name(node[i], path + "[" + std::to_string(i) + "]");
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      Fail(node[i], path + "[" + std::to_string(i) + "]", "'" + name + "' is named twice");
    }
    names.push_back(name);
  }
  return names;
}

std::vector<double> YamlReader::JointValues(const YAML::Node& node, const std::string& path,
                                            const std::vector<std::string>& joints,
                                            std::vector<double> defaults) const {
  if (node.IsSequence()) {
    if (node.size() != joints.size()) {
      Fail(node, path,
           "expected " + std::to_string(joints.size()) + " values (" + Join(joints, ", ") + "), got " +
               std::to_string(node.size()));
    }
    return Numbers(node, path);
  }
  if (!node.IsMap()) Fail(node, path, "expected a list of values or a map of joint names to values");
  for (const auto& item : node) {
    const std::string name = String(item.first, path);
    auto it = std::find(joints.begin(), joints.end(), name);
    if (it == joints.end()) Fail(item.first, path + "." + name, "unknown joint; expected one of: " + Join(joints, ", "));
    defaults[it - joints.begin()] = Number(item.second, path + "." + name);
  }
  return defaults;
}

}  // namespace xstiff
