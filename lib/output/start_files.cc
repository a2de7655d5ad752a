#include "output/start_files.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/input_file.h"
#include "output/provenance.h"
#include "record/atomic_file.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

struct RunKey {
  std::string resolved_hash, inputs_hash;
};

RunKey KeyOf(const Scenario& s) { return {ResolvedHash(s), InputsHash(s)}; }

std::string StartText(const RunKey& key, int start, const StartSolution& solution) {
  const SolveStats& st = solution.stats;
  nlohmann::ordered_json j;
  j["resolved_hash"] = key.resolved_hash;
  j["inputs_hash"] = key.inputs_hash;
  j["start"] = start;
  j["seed"] = st.seed;
  j["status"] = st.status;
  j["status_name"] = st.status_name;
  j["success"] = st.success;
  j["iterations"] = st.iterations;
  j["objective"] = st.objective;
  j["ee_speed"] = st.ee_speed;
  j["constraint_violation"] = st.constraint_violation;
  j["z"] = std::vector<double>(solution.z.data(), solution.z.data() + solution.z.size());
  return j.dump() + "\n";
}

std::optional<StartSolution> ParseStart(const std::string& text, const RunKey& key, int start) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || j.value("resolved_hash", "") != key.resolved_hash ||
      j.value("inputs_hash", "") != key.inputs_hash || j.value("start", -1) != start) {
    return std::nullopt;
  }
  try {
    StartSolution solution;
    SolveStats& st = solution.stats;
    st.seed = j.at("seed").get<std::uint64_t>();
    st.status = j.at("status").get<int>();
    st.status_name = j.at("status_name").get<std::string>();
    st.success = j.at("success").get<bool>();
    st.iterations = j.at("iterations").get<int>();
    st.objective = j.at("objective").get<double>();
    st.ee_speed = j.at("ee_speed").get<double>();
    st.constraint_violation = j.at("constraint_violation").get<double>();
    const std::vector<double> z = j.at("z").get<std::vector<double>>();  // null (a NaN) throws
    solution.z = Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size()));
    return solution;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::optional<StartSolution> ReadStart(const VariantFolder& folder, const RunKey& key, int start) {
  const std::string path = StartFile(folder, start);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    // a 7-joint throw with N = 400 is about 1 MB of text
    return ParseStart(ReadInputFile({path, "solved start", std::size_t{64} << 20}), key, start);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace

std::string StartFile(const VariantFolder& folder, int start) {
  return (fs::path(folder.Starts()) / ("start_" + std::to_string(start) + ".json")).string();
}

void WriteStartFile(const VariantFolder& folder, const Scenario& s, int start, const StartSolution& solution) {
  WriteFileAtomic(StartFile(folder, start), StartText(KeyOf(s), start, solution));
}

std::optional<StartSolution> ReadStartFile(const VariantFolder& folder, const Scenario& s, int start) {
  return ReadStart(folder, KeyOf(s), start);
}

StartStore StartFileStore(const VariantFolder& folder, const Scenario& s, bool reuse) {
  const RunKey key = KeyOf(s);
  StartStore store;
  store.save = [folder, key](int start, const StartSolution& solution) {
    WriteFileAtomic(StartFile(folder, start), StartText(key, start, solution));
  };
  if (reuse) store.load = [folder, key](int start) { return ReadStart(folder, key, start); };
  return store;
}

void RemoveStartFiles(const VariantFolder& folder) {
  std::error_code ignored;
  fs::remove_all(folder.Starts(), ignored);
}

}  // namespace xstiff
