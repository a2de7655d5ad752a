// Shard markers: written atomically, read through the safe reader (shard_marker.h).
#include "batch/shard_marker.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/input_file.h"
#include "record/atomic_file.h"

namespace xstiff {

void WriteShardMarker(const OutputLayout& out, int k, int n) {
  std::filesystem::create_directories(out.root());
  nlohmann::ordered_json j;
  j["shard"] = k;
  j["of"] = n;
  WriteFileAtomic(out.ShardJson(), j.dump(2) + "\n");
}

std::vector<ShardMarker> ReadShardMarkers(const std::vector<std::string>& folders) {
  std::vector<ShardMarker> markers;
  for (const std::string& folder : folders) {
    const std::string path = OutputLayout(folder).ShardJson();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(ReadInputFile({path, "shard marker", 4096}));
      const int k = j.at("shard").get<int>(), n = j.at("of").get<int>();
      if (k >= 1 && k <= n) markers.push_back({k, n, folder});
    } catch (const std::exception&) {  // InputError or a JSON error: not a marker
    }
  }
  return markers;
}

std::string MissingRunDetail(const std::vector<ShardMarker>& markers, size_t index) {
  if (markers.empty()) return "no shard has complete outputs";
  const int n = markers.front().n;
  for (const ShardMarker& m : markers) {
    if (m.n != n) return "no shard has complete outputs (the --shards folders ran different shard counts)";
  }
  const int k = static_cast<int>(index % n) + 1;
  const std::string shard = "shard " + std::to_string(k) + "/" + std::to_string(n);
  for (const ShardMarker& m : markers) {
    if (m.k == k) return shard + " (" + m.folder + ") did not complete it: rerun that shard with --resume";
  }
  return shard + " is missing: no --shards folder ran it (its task was killed or never started); run "
         "`xstiff batch ... --shard " + std::to_string(k) + "/" + std::to_string(n) + " --resume`";
}

}  // namespace xstiff
