#include "output/provenance.h"

#include <mujoco/mujoco.h>

#include "model/model_files.h"

namespace xstiff {

std::string CpuArchitecture() {
#if defined(__x86_64__)
  return "x86_64";
#elif defined(__aarch64__)
  return "aarch64";
#else
  return "unknown";
#endif
}

nlohmann::ordered_json Provenance(const Scenario& s) {
  nlohmann::ordered_json p;
  p["xstiff_version"] = XSTIFF_VERSION;
  p["mujoco_version"] = mj_versionString();
  p["cpu_architecture"] = CpuArchitecture();
  p["scenario_file"] = s.source_file;
  p["scenario_hash"] = s.source_hash;
  const std::string resolved = ResolvedScenarioYaml(s);
  p["resolved_hash"] = HashHex(resolved);  // `batch --resume` compares both
  p["inputs_hash"] = InputsHash(s);
  p["resolved_scenario"] = resolved;
  return p;
}

std::string ResolvedHash(const Scenario& s) { return HashHex(ResolvedScenarioYaml(s)); }

std::string InputsHash(const Scenario& s, const std::string& tool_version) {
  std::string key = "xstiff " + tool_version + "\n";
  for (const ModelFile& f : ReadModelFiles(s.model)) {
    key += f.name + "\n" + (f.found ? std::to_string(f.bytes.size()) + "\n" + f.bytes : std::string("missing\n"));
  }
  return HashHex(key);
}

}  // namespace xstiff
