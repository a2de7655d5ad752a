#include "scenario/folder_names.h"

#include <algorithm>
#include <cctype>
#include <regex>

#include "common/join.h"

namespace xstiff {

const std::vector<std::string>& ReservedOutputNames() {
  static const std::vector<std::string> names = {
      // DIR
      "summary.json", "summary.md", "shard.json", "report.md", "report.html", "results_table.md",
      // DIR/<scenario>/
      "comparison.json", "comparison.md", "phase_compare.png", "compare",
      // DIR/<scenario>/<run>/
      "timeseries.csv", "timeseries.diverged.csv", "metrics.json", "scenario.yaml", "phase_portrait.png",
      "ee_path.png", "timeseries.png", "frames", "video.mp4", "starts", "complete.json"};
  return names;
}

std::string FolderNameProblem(const std::string& name) {
  if (name.size() > kMaxFolderNameBytes) {
    return "the name is " + std::to_string(name.size()) + " bytes long; a name is at most " +
           std::to_string(kMaxFolderNameBytes) + " bytes (it names an output folder, and a file system allows 255 "
           "bytes per path component, with room for the suffixes xstiff adds)";
  }
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::vector<std::string>& reserved = ReservedOutputNames();
  static const std::regex patterns(
      "sweep_.*\\.png|fig[0-9]+_[0-9]+\\.(svg|pdf|png)|fig[0-9]+_(series|overlay)_.*\\.png|hand[0-9]*\\.csv|.*\\.tmp\\..*");
  if (std::find(reserved.begin(), reserved.end(), lower) != reserved.end() || std::regex_match(lower, patterns)) {
    return "'" + name + "' is the name of a file xstiff writes in its output folders (" + Join(reserved, ", ") +
           ", sweep_<metric>.png, figNN_MM.svg|pdf|png, figNN_series|overlay_<variant>.png, hand.csv, handN.csv, *.tmp.*); "
           "choose another name";
  }
  return "";
}

}  // namespace xstiff
