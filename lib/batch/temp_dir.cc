#include "batch/temp_dir.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "common/errors.h"

namespace xstiff {

TempDir::TempDir(const char* prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (std::string(prefix) + "XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) throw RunError("cannot create a temporary folder: " + std::string(std::strerror(errno)));
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace xstiff
