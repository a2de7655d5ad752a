#include "output/provenance.h"

#include <mujoco/mujoco.h>

#include "model/mjcf_files.h"
#include "scenario/replay_file.h"
#include "scenario/scenario_model.h"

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
  const std::string model = InputsHash(PreparedModelOf(s)->files, tool_version);
  // the other files a scenario names: a replay's rows as read (the resolved scenario keeps
  // only the file's name). Without one, the hash is the model's alone, as before.
  // only the file's name). Each by the name its run's folder keeps it under, not by where it
  // was read from: a moved trial folder replays to the same provenance.
  std::string replays;
  if (const VirtualCouplingSpec* v = s.virtual_coupling()) {
    size_t index = 0;
    for (const InteractionSpec& spec : v->interactions) {
      if (const ReplaySpec* p = std::get_if<ReplaySpec>(&spec)) {
        replays += "replay " + ReplayFileName(index++) + "\n" + ReplayFileText(p->rows);
      }
    }
  }
  return replays.empty() ? model : HashHex(model + "\n" + replays);
}

std::string InputsHash(const std::vector<MjcfFile>& files, const std::string& tool_version) {
  std::string key = "xstiff " + tool_version + "\n";
  const std::string folder = files.empty() ? "" : files.front().path.substr(0, files.front().path.size() -
                                                                               FileNameOf(files.front().path).size());
  for (size_t i = 0; i < files.size(); ++i) {
    // the model file by its name, every other file by its path from the model's folder (as
    // an include or a mesh names it), so the hash does not depend on where the tree lies
    const std::string& path = files[i].path;
    const bool inside = i > 0 && !folder.empty() && path.compare(0, folder.size(), folder) == 0;
    const std::string name = i == 0 ? FileNameOf(path) : inside ? path.substr(folder.size()) : path;
    key += name + "\n" + std::to_string(files[i].bytes.size()) + "\n" + files[i].bytes;
  }
  return HashHex(key);
}

}  // namespace xstiff
