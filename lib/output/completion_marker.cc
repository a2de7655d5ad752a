#include "output/completion_marker.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/errors.h"
#include "common/input_file.h"
#include "record/atomic_file.h"
#include "scenario/scenario.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// an output file read back for its hash: far above any frame, figure or video xstiff writes
constexpr std::size_t kMaxOutputFileBytes = std::size_t{2} << 30;
// the marker itself: a line per file (a long video is a few thousand frames)
constexpr std::size_t kMaxMarkerBytes = std::size_t{16} << 20;

std::string MarkerPath(const VariantFolder& folder) { return folder.CompletionMarker(); }

// an interrupted atomic write's temporary (record/atomic_file.cc: NAME.tmp.PID.N)
bool IsTemporary(const std::string& name) { return name.find(".tmp.") != std::string::npos; }

// The folder's regular files, paths from the folder, sorted; links and other kinds are not
// followed or listed (the writers refuse a folder that holds a link: output/no_links.h).
std::vector<std::string> RegularFiles(const VariantFolder& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder.dir(), fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const fs::file_status status = it->symlink_status(ec);
    if (ec || !fs::is_regular_file(status)) continue;
    const std::string relative = fs::path(it->path()).lexically_relative(folder.dir()).generic_string();
    if (relative == "complete.json" || IsTemporary(it->path().filename().string())) continue;
    files.push_back(relative);
  }
  if (ec) throw RunError("cannot list the run's folder " + folder.dir() + ": " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

std::string ReadOutput(const std::string& path) {
  return ReadInputFile({path, "run output", kMaxOutputFileBytes, InputContent::kBinary});
}

}  // namespace

void WriteCompletionMarker(const VariantFolder& folder) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const std::string& relative : RegularFiles(folder)) {
    std::string bytes;
    try {
      bytes = ReadOutput((fs::path(folder.dir()) / relative).string());
    } catch (const InputError& e) {
      throw RunError(std::string("cannot read back a file just written: ") + e.what());
    }
    nlohmann::ordered_json entry;
    entry["path"] = relative;
    entry["bytes"] = bytes.size();
    entry["fnv1a64"] = HashHex(bytes);
    list.push_back(entry);
  }
  nlohmann::ordered_json j;
  j["files"] = list;
  WriteFileAtomic(MarkerPath(folder), j.dump(1) + "\n");
}

void RemoveCompletionMarker(const VariantFolder& folder) {
  std::error_code ignored;
  fs::remove(MarkerPath(folder), ignored);
}

bool CompletionMarkerHolds(const VariantFolder& folder) {
  try {
    struct stat link {};
    if (::lstat(MarkerPath(folder).c_str(), &link) != 0 || !S_ISREG(link.st_mode)) return false;
    const nlohmann::json j =
        nlohmann::json::parse(ReadInputFile({MarkerPath(folder), "completion marker", kMaxMarkerBytes}), nullptr, false);
    if (!j.is_object() || !j.contains("files") || !j["files"].is_array()) return false;
    bool has_metrics = false;
    for (const nlohmann::json& entry : j["files"]) {
      const std::string relative = entry.at("path").get<std::string>();
      const fs::path path = fs::path(folder.dir()) / relative;
      // inside the folder, read lexically: a marker naming ../x is not ours
      if (relative.empty() || fs::path(relative).is_absolute() || !LexicallyInside(folder.dir(), path.string())) return false;
      // every component below the folder a real folder or file, never a link
      fs::path walk = folder.dir();
      for (const fs::path& part : fs::path(relative)) {
        walk /= part;
        if (::lstat(walk.c_str(), &link) != 0 || S_ISLNK(link.st_mode)) return false;
      }
      if (!S_ISREG(link.st_mode) || static_cast<std::uint64_t>(link.st_size) != entry.at("bytes").get<std::uint64_t>()) {
        return false;  // missing, cut short or grown: no need to read it
      }
      if (HashHex(ReadOutput(path.string())) != entry.at("fnv1a64").get<std::string>()) return false;
      has_metrics = has_metrics || relative == "metrics.json";
    }
    return has_metrics;
  } catch (const std::exception&) {
    return false;  // unreadable, not JSON of this shape, a file gone while read: not complete
  }
}

}  // namespace xstiff
