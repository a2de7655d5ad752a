// The order metrics are listed in for a reader (comparison.md, the report): the whole-run
// metrics first, by name, then the per-joint ones ("fit:joint1") grouped by what they measure
// and, within a group, in the model's joint order, not the alphabet's (joint10 after joint9).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "run/variant_outcome.h"

namespace xstiff {

// The metric names (each once) in that order. `joints` is the model's joint order; a suffix
// that names no joint sorts after the joints, by name.
std::vector<std::string> MetricDisplayOrder(const std::set<std::string>& names, const std::vector<std::string>& joints);

// Every metric any of the outcomes has, in that order, the joints taken from their model.
std::vector<std::string> MetricDisplayOrder(const std::vector<const VariantOutcome*>& outcomes);

// The scalar joints of the model, in model order (empty if the model no longer loads, as in a
// report on an old output folder: the order then falls back to names).
std::vector<std::string> ModelJointOrder(const std::string& model_path);
// the same on the scenario's prepared model (scenario_model.h PreparedModelOf)
std::vector<std::string> ModelJointOrder(const Scenario& s);

}  // namespace xstiff
