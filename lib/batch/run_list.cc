#include "batch/run_list.h"

#include <algorithm>
#include <filesystem>

#include "common/errors.h"

namespace xstiff {

std::vector<std::string> ExpandScenarioPaths(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(path)) {
        if (entry.is_regular_file() && entry.path().extension() == ".yaml") found.push_back(entry.path().string());
      }
      if (found.empty()) throw InputError(path + ": directory holds no *.yaml scenario files");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(path);  // LoadScenarioFile reports a missing file
    }
  }
  return files;
}

std::vector<RunRef> AllRuns(const std::vector<ScenarioFile>& files) {
  std::vector<RunRef> runs;
  for (size_t f = 0; f < files.size(); ++f) {
    for (size_t v = 0; v < files[f].variants.size(); ++v) runs.push_back({f, v});
  }
  return runs;
}

std::vector<RunRef> Shard(const std::vector<RunRef>& runs, int k, int n) {
  std::vector<RunRef> slice;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (static_cast<int>(i % n) == k - 1) slice.push_back(runs[i]);
  }
  return slice;
}

std::pair<int, int> ParseShard(const std::string& text) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || k < 1 || n < 1 || k > n) {
    throw InputError("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  }
  return {k, n};
}

}  // namespace xstiff
