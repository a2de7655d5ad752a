// Helpers of the round-three hostile-input tests (issue 26): a short run to write, mutate and
// resume, and the statuses a batch summary gives its runs.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

#include "test_support.h"

namespace xstiff::test {

// A scenario file of short free runs of the double pendulum (0.3 s each): one per name in
// `variants` (k growing), or one default run when it is empty. `name`: its `name:`, if given.
inline std::string QuickScenario(const std::vector<std::string>& variants = {}, const std::string& name = "") {
  std::string yaml = (name.empty() ? "" : "name: " + name + "\n") + "model: " + SourcePath("models/double_pendulum.xml") +
                     "\nduration: 0.3\ninitial: {q: [0.3, -0.2]}\nstiffness: {law: diagonal, k: [20, 20]}\n";
  if (variants.empty()) return yaml;
  yaml += "variants:\n";
  for (size_t i = 0; i < variants.size(); ++i) {
    yaml += "  " + variants[i] + ":\n    stiffness: {law: diagonal, k: " + std::to_string(20 + 5 * i) + "}\n";
  }
  return yaml;
}

// "scenario/variant" → status, from DIR/summary.json (empty if it cannot be read)
inline std::map<std::string, std::string> SummaryStatuses(const std::filesystem::path& out) {
  std::map<std::string, std::string> statuses;
  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "summary.json"), nullptr, false);
  if (!j.is_object() || !j.contains("rows")) return statuses;
  for (const auto& row : j["rows"]) {
    statuses[row["scenario"].get<std::string>() + "/" + row["variant"].get<std::string>()] = row["status"].get<std::string>();
  }
  return statuses;
}

}  // namespace xstiff::test
