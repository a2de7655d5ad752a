// A unique temporary folder under the system's temp path, removed with everything in it when
// the owner goes: a worker's log, the outputs of a run nobody keeps, a batch's scratch starts.
#pragma once

#include <filesystem>

namespace xstiff {

class TempDir {
 public:
  // RunError when the folder cannot be made
  explicit TempDir(const char* prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace xstiff
