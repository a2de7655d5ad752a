// The keys about judging a run: `metrics:` (how metrics are computed), `divergence:` (when a
// free simulation counts as diverged) and `expect:` (bounds `xstiff check` gates on; metric
// names in docs/metrics.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// metrics: {omega_nominal, skip}. omega_nominal 0 keeps the law's (set by the stiffness
// section, so call after it). label: the " (variant x)" suffix of the key paths.
void ParseMetrics(const YamlReader& r, const YAML::Node& node, const std::string& label, Scenario& s);

// divergence: {energy_growth}; only for free simulations, so call after the run kind is known.
void ParseDivergence(const YamlReader& r, const YAML::Node& node, const std::string& label, Scenario& s);

// The metrics a run of s reports (metrics/metric_names.h), for expect: and report:; call after
// the run kind is known. joints: the model's joint names.
std::vector<std::string> KnownMetricNames(const std::vector<std::string>& joints, const Scenario& s);

// expect: {metric: {min, max}}; the names are checked against the run kind's metrics, so call
// after it is known. joints: the model's joint names.
void ParseExpectations(const YamlReader& r, const YAML::Node& node, const std::string& label,
                       const std::vector<std::string>& joints, Scenario& s);

}  // namespace xstiff
