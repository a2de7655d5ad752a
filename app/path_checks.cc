#include "path_checks.h"

#include <sys/stat.h>

#include <algorithm>
#include <string>

namespace xstiff::cli {
namespace {

// What `mode` names, for messages: "a regular file", "a FIFO (named pipe)", ...
std::string Kind(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symlink";
  return "not a regular file";
}

// An output folder's own path must leave room for what goes below it: a scenario's and a run's
// folder (up to 200 bytes each, scenario/folder_names.h) and a file name with its temporary
// suffix, within the system's 4096-byte path limit; each of its components at most 255 bytes.
constexpr size_t kMaxOutputPathBytes = 3400;
constexpr size_t kMaxComponentBytes = 255;

std::string CheckPathLength(const std::string& path) {
  if (path.size() > kMaxOutputPathBytes) {
    return "the path is " + std::to_string(path.size()) + " bytes long; an output folder's path is at most " +
           std::to_string(kMaxOutputPathBytes) + " bytes (its runs' folders and files go below it); choose a shorter one";
  }
  size_t begin = 0;
  while (begin <= path.size()) {
    const size_t slash = std::min(path.find('/', begin), path.size());
    if (slash - begin > kMaxComponentBytes) {
      return "a folder name in the path is " + std::to_string(slash - begin) + " bytes long ('" +
             path.substr(begin, 40) + "...'); a file system allows at most " + std::to_string(kMaxComponentBytes);
    }
    begin = slash + 1;
  }
  return "";
}

std::string CheckRunFolder(const std::string& path) {
  if (path.empty()) return "an empty path would write into the working folder; expected a folder name";
  if (path.find('\0') != std::string::npos) return "the path holds a NUL byte; expected a folder name";
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) return "";  // absent: made by the first write
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) return path + " is a symlink to nothing; expected a folder";
  if (!S_ISDIR(target.st_mode)) return path + " is " + Kind(target.st_mode) + "; expected a folder";
  return "";
}

std::string CheckOutputFolder(const std::string& path) {
  if (const std::string too_long = CheckPathLength(path); !too_long.empty() && path.find('\0') == std::string::npos) {
    return too_long;
  }
  return CheckRunFolder(path);
}

std::string CheckOutputFile(const std::string& path) {
  if (path.empty()) return "an empty path; expected a file name";
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) return "";
  if (S_ISREG(link.st_mode) || S_ISLNK(link.st_mode)) return "";  // a symlink is replaced, never its target
  return path + " is " + Kind(link.st_mode) + "; expected a regular file to write (it is not replaced)";
}

std::string CheckExistingFolder(const std::string& path) {
  if (path.empty()) return "an empty path; expected a folder";
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) return path + ": no such folder";
  if (!S_ISDIR(target.st_mode)) return path + " is " + Kind(target.st_mode) + "; expected a folder";
  return "";
}

}  // namespace

const CLI::Validator kOutputFolder(CheckOutputFolder, "DIR");
const CLI::Validator kRunFolder(CheckRunFolder, "DIR");
const CLI::Validator kOutputFile(CheckOutputFile, "FILE");
const CLI::Validator kExistingFolder(CheckExistingFolder, "DIR");

}  // namespace xstiff::cli
