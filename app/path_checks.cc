#include "path_checks.h"

#include <sys/stat.h>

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

std::string CheckOutputFolder(const std::string& path) {
  if (path.empty()) return "an empty path would write into the working folder; expected a folder name";
  if (path.find('\0') != std::string::npos) return "the path holds a NUL byte; expected a folder name";
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) return "";  // absent: made by the first write
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) return path + " is a symlink to nothing; expected a folder";
  if (!S_ISDIR(target.st_mode)) return path + " is " + Kind(target.st_mode) + "; expected a folder";
  return "";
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
const CLI::Validator kOutputFile(CheckOutputFile, "FILE");
const CLI::Validator kExistingFolder(CheckExistingFolder, "DIR");

}  // namespace xstiff::cli
