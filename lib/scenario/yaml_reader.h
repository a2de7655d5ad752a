// Typed, located reads of YAML nodes for the scenario loader: every failure names the file,
// line, column, key path and what was expected. Only the loader includes this.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace xstiff {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  // Throws InputError "file:line:col: path: message".
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path, const std::string& message) const;
  std::string Where(const YAML::Node& node) const;  // "file:line:col"

  void RequireMap(const YAML::Node& node, const std::string& path) const;
  // Every key of the map must be in allowed; an unknown key lists the allowed ones.
  void RejectUnknownKeys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const;

  double Number(const YAML::Node& node, const std::string& path) const;  // finite
  double PositiveNumber(const YAML::Node& node, const std::string& path) const;
  double NonNegativeNumber(const YAML::Node& node, const std::string& path) const;
  bool Bool(const YAML::Node& node, const std::string& path) const;
  std::string String(const YAML::Node& node, const std::string& path) const;
  std::string Choice(const YAML::Node& node, const std::string& path, const std::vector<std::string>& choices) const;
  // A number or a sequence of numbers.
  std::vector<double> Numbers(const YAML::Node& node, const std::string& path) const;
  std::vector<std::string> Strings(const YAML::Node& node, const std::string& path) const;
  // Per-joint values: a sequence in the order of `joints`, or a map joint name → value
  // (joints not named keep `defaults`).
  std::vector<double> JointValues(const YAML::Node& node, const std::string& path,
                                  const std::vector<std::string>& joints, std::vector<double> defaults) const;

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

std::string Join(const std::vector<std::string>& items, const std::string& separator);

}  // namespace xstiff
