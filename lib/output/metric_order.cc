#include "output/metric_order.h"

#include "scenario/scenario_model.h"

#include <algorithm>
#include <exception>
#include <set>
#include <tuple>

#include "model/model.h"

namespace xstiff {

std::vector<std::string> MetricDisplayOrder(const std::set<std::string>& names, const std::vector<std::string>& joints) {
  // (is per joint, group, joint index or joints.size() for another suffix, full name)
  auto key = [&](const std::string& name) {
    const size_t colon = name.rfind(':');
    if (colon == std::string::npos) return std::make_tuple(0, std::string(), size_t{0}, name);
    const std::string suffix = name.substr(colon + 1);
    const size_t index = std::find(joints.begin(), joints.end(), suffix) - joints.begin();
    return std::make_tuple(1, name.substr(0, colon), index, name);
  };
  std::vector<std::string> order(names.begin(), names.end());
  std::stable_sort(order.begin(), order.end(), [&](const std::string& a, const std::string& b) { return key(a) < key(b); });
  return order;
}

std::vector<std::string> MetricDisplayOrder(const std::vector<const VariantOutcome*>& outcomes) {
  std::set<std::string> names;
  for (const VariantOutcome* o : outcomes) {
    for (const auto& item : o->metrics) names.insert(item.first);
  }
  return MetricDisplayOrder(names, outcomes.empty() ? std::vector<std::string>{}
                                                    : ModelJointOrder(outcomes.front()->scenario));
}

std::vector<std::string> ModelJointOrder(const Scenario& s) {
  std::vector<std::string> names;
  try {
    for (const ScalarJoint& j : ScalarJoints(PreparedModelOf(s)->get())) names.push_back(j.name);
  } catch (const std::exception&) {
    return {};  // the model changed since the run (merge, report): list by name
  }
  return names;
}

std::vector<std::string> ModelJointOrder(const std::string& model_path) {
  std::vector<std::string> names;
  try {
    const ModelPtr m = LoadModel(model_path);
    for (const ScalarJoint& j : ScalarJoints(m.get())) names.push_back(j.name);
  } catch (const std::exception&) {
    return {};  // the model changed since the run (merge, report): list by name
  }
  return names;
}

}  // namespace xstiff
