// Typed, located reads of YAML nodes for the scenario loader: every failure names the file,
// line, column, key path and what was expected. Only the loader includes this.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/enum_names.h"
#include "common/errors.h"
#include "common/join.h"

namespace xstiff {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  // Throws InputError "file:line:col: path: message".
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path, const std::string& message) const;
  // "file:line:col"; a null value at its key (yaml-cpp marks a null at the next token), a
  // node with no place (missing, or built by the loader) as the file alone
  std::string Where(const YAML::Node& node) const;
  // Remembers that null `value` is the value of `key` (yaml_document_check.cc, for Where).
  void NoteNullValue(const YAML::Node& value, const YAML::Node& key);
  // Remembers that `made`, a node the loader built (a variant merged over the base, a sweep
  // value set into a document), stands for `origin` in the file, for Where.
  void NoteOrigin(const YAML::Node& made, const YAML::Node& origin) const;
  // The origins noted so far, and forgetting those noted since: a sweep point's built
  // document is dropped once its run is parsed (kept, 10,000 points held 9 GB and every
  // Where() walked them all).
  size_t OriginCount() const { return origins_.size(); }
  void ForgetOriginsSince(size_t count) const { origins_.resize(count); }
  // Runs f; an InputError it throws (from the model or stiffness layers, which know no YAML)
  // comes out located at node and path.
  template <class F>
  auto Located(const YAML::Node& node, const std::string& path, F&& f) const -> decltype(f());

  // The node of `key` itself in `map`, for an error about the key rather than its value (a
  // null value, `virtual:`, has no place of its own: yaml-cpp marks the next token).
  YAML::Node KeyOf(const YAML::Node& map, const std::string& key) const;

  void RequireMap(const YAML::Node& node, const std::string& path) const;
  // Every key of the map must be in allowed; an unknown key lists the allowed ones.
  void RejectUnknownKeys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const;

  double Number(const YAML::Node& node, const std::string& path) const;  // finite
  double PositiveNumber(const YAML::Node& node, const std::string& path) const;
  double NonNegativeNumber(const YAML::Node& node, const std::string& path) const;
  bool Bool(const YAML::Node& node, const std::string& path) const;
  std::string String(const YAML::Node& node, const std::string& path) const;
  std::string Name(const YAML::Node& node, const std::string& path) const;  // a non-empty string
  std::string Choice(const YAML::Node& node, const std::string& path, const std::vector<std::string>& choices) const;
  // One of an enum's names (common/enum_names.h), as the enum.
  template <class E, std::size_t N>
  E Enum(const YAML::Node& node, const std::string& path, const EnumName<E> (&names)[N]) const {
    E value = names[0].value;
    FromName(names, Choice(node, path, NamesOf(names)), value);
    return value;
  }
  // A number or a sequence of numbers.
  std::vector<double> Numbers(const YAML::Node& node, const std::string& path) const;
  std::vector<std::string> Strings(const YAML::Node& node, const std::string& path) const;
  // At least one name, none empty, none twice (a list of joints or sites).
  std::vector<std::string> DistinctNames(const YAML::Node& node, const std::string& path) const;
  // DistinctNames, each one of `joints` (the model's), else "unknown joint 'x'; expected one of: ..."
  std::vector<std::string> DistinctJointNames(const YAML::Node& node, const std::string& path,
                                              const std::vector<std::string>& joints) const;
  // Per-joint values: a sequence in the order of `joints`, or a map joint name → value
  // (joints not named keep `defaults`).
  std::vector<double> JointValues(const YAML::Node& node, const std::string& path,
                                  const std::vector<std::string>& joints, std::vector<double> defaults) const;

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::map<std::pair<int, int>, YAML::Mark> null_keys_;  // a null value's (line, column) → its key's mark
  // built node → the node of the file it stands for; filled while the runs are built, so mutable
  mutable std::vector<std::pair<YAML::Node, YAML::Node>> origins_;
};


template <class F>
auto YamlReader::Located(const YAML::Node& node, const std::string& path, F&& f) const -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    Fail(node, path, e.what());
  }
}

}  // namespace xstiff
