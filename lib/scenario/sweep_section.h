// Parses the top-level `sweep:` mapping of a scenario file and applies a grid point to a
// variant's document (docs/scenarios.md, "Sweeps"). Two forms per axis:
//   stiffness.lambda: [10, 25, 50]          key path → values; the axis is named "lambda"
//   lambda:                                  named axis with a key path per variant
//     values: [10, 25, 50]
//     set: {c: stiffness.lambda, u: stiffness.k}   (or one path for every variant)
//     labels: [soft, mid, stiff]             required when values are not plain scalars
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "scenario/sweep_spec.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// Runs of one file (variants x sweep grid): the grid is expanded in memory and every run is
// validated at load; beyond this a sweep is a typo (a value list pasted twice) or a job for
// several files and `--shard`.
constexpr size_t kMaxRuns = 10000;

struct SweepAxisNodes {
  SweepAxis axis;
  std::vector<YAML::Node> values;              // kept as nodes: each keeps its line and column
  std::map<std::string, std::string> paths;    // variant → key path; key "" = every variant
  const std::string& PathFor(const std::string& variant) const;
};

// `variants`: the file's variant names ("default" when it has none); `top_keys`: the keys a
// path may start with.
std::vector<SweepAxisNodes> ParseSweepSection(const YamlReader& r, const YAML::Node& node,
                                              const std::vector<std::string>& variants,
                                              const std::vector<std::string>& top_keys);

// Every grid point as one value index per axis; the first axis varies slowest.
std::vector<std::vector<size_t>> SweepGrid(const std::vector<SweepAxisNodes>& axes);

// `doc` with `value` at `path` ("stiffness.lambda", "interactions[0].direction"). Nodes on the
// path are copied, never changed in place: variant documents share nodes with the base.
// `where` locates errors (the sweep value).
YAML::Node WithValueAt(const YamlReader& r, const YAML::Node& doc, const std::string& path,
                       const YAML::Node& value, const YAML::Node& where);

}  // namespace xstiff
