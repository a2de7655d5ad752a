#include "batch/run_list.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <set>

#include "common/errors.h"
#include "run/run_kinds.h"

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

std::vector<ScenarioFile> LoadScenarioFiles(const std::vector<std::string>& paths, const std::string& only_variant) {
  std::vector<ScenarioFile> loaded;
  for (const std::string& path : ExpandScenarioPaths(paths)) loaded.push_back(LoadScenarioFile(path));
  // one output folder per scenario name: two files of one name would overwrite each other
  for (size_t a = 0; a < loaded.size(); ++a) {
    for (size_t b = 0; b < a; ++b) {
      if (loaded[a].name != loaded[b].name) continue;
      throw InputError(loaded[b].path + " and " + loaded[a].path + " both name their scenario '" + loaded[a].name +
                       "' (`name:` or the file stem): their outputs would overwrite each other in " +
                       "OUT/" + loaded[a].name + "/; give one a different `name:`, or the file once");
    }
  }
  if (only_variant.empty()) return loaded;
  for (ScenarioFile& file : loaded) {
    std::vector<Scenario> kept;
    for (const Scenario& s : file.variants) {
      if (s.variant == only_variant || s.base_variant == only_variant) kept.push_back(s);  // a sweep: all its points
    }
    if (kept.empty()) throw InputError(file.path + ": no variant named '" + only_variant + "'");
    file.variants = kept;
  }
  return loaded;
}

std::vector<RunRef> AllRuns(const std::vector<ScenarioFile>& files) {
  std::vector<RunRef> runs;
  for (size_t f = 0; f < files.size(); ++f) {
    for (size_t v = 0; v < files[f].variants.size(); ++v) runs.push_back({f, v});
  }
  return runs;
}

std::vector<RunRef> ShardUnits(const std::vector<ScenarioFile>& files) {
  std::vector<RunRef> units;
  for (const RunRef& r : AllRuns(files)) {
    const Scenario& s = files[r.file].variants[r.variant];
    const int starts = KindOf(s).PartCount(s);
    if (starts <= 1) {
      units.push_back(r);
      continue;
    }
    for (int k = 0; k < starts; ++k) units.push_back({r.file, r.variant, k});
  }
  return units;
}

std::vector<RunRef> Shard(const std::vector<RunRef>& units, int k, int n) {
  using Run = std::pair<size_t, size_t>;
  std::map<Run, int> starts_in_all, starts_in_slice;
  std::vector<RunRef> slice;
  for (size_t i = 0; i < units.size(); ++i) {
    const Run run{units[i].file, units[i].variant};
    if (units[i].part >= 0) ++starts_in_all[run];
    if (static_cast<int>(i % n) != k - 1) continue;
    slice.push_back(units[i]);
    if (units[i].part >= 0) ++starts_in_slice[run];
  }
  std::vector<RunRef> whole;
  std::set<Run> given;
  for (const RunRef& u : slice) {
    const Run run{u.file, u.variant};
    if (u.part < 0 || starts_in_slice[run] < starts_in_all[run]) {
      whole.push_back(u);
    } else if (given.insert(run).second) {
      whole.push_back({u.file, u.variant, -1});
    }
  }
  return whole;
}

std::pair<int, int> ParseShard(const std::string& text) {
  // strictly: two decimal integers of int range and a '/', nothing else (no sign, space or
  // trailing text; 4294967297 is out of range, not 1)
  const auto fail = [&](const std::string& why) {
    throw InputError("--shard: expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) + ", got '" + text +
                     "'" + (why.empty() ? "" : ": " + why));
  };
  const size_t slash = text.find('/');
  if (text.empty()) fail("it is empty");
  if (slash == std::string::npos) fail("no '/'");
  auto number = [&](const std::string& part, const char* name) {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos) {
      fail(std::string(name) + " is not a whole number of digits");
    }
    long long v = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (ec != std::errc() || end != part.data() + part.size() || v > kMaxShards) {
      fail(std::string(name) + " = " + part + " is out of range");
    }
    return static_cast<int>(v);
  };
  const int k = number(text.substr(0, slash), "K");
  const int n = number(text.substr(slash + 1), "N");
  if (k < 1 || n < 1 || k > n) fail("");
  return {k, n};
}

}  // namespace xstiff
