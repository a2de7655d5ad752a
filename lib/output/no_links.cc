#include "output/no_links.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/errors.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// an output folder of a large sweep with frames holds some 10⁵ entries; a walk past this many
// is not a folder xstiff wrote (or a loop the link check did not see)
constexpr std::size_t kMaxEntries = 5'000'000;

[[noreturn]] void RefuseEntry(const std::string& root, const std::string& entry, const std::string& what,
                              const char* kind) {
  throw InputError(entry + " is " + kind + " inside the " + what + " " + root +
                   "; xstiff writes and reads only the files and folders it made there and follows no link out of "
                   "it: remove it, or give another folder");
}

// InputError if `path` (lstat'ed, so a link is seen as one) is a symbolic link. A FIFO, socket
// or device is no way out: the readers refuse it unopened (common/input_file.h), the marker
// check takes it for a missing file, and the writers remove it before writing.
void CheckEntry(const std::string& root, const std::string& path, const std::string& what) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw InputError(path + ": cannot be examined inside the " + what + " " + root + ": " + std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode)) RefuseEntry(root, path, what, "a symbolic link");
}

}  // namespace

void RefuseLinksBelow(const std::string& root, const std::string& path, const std::string& what) {
  // from root down to path, each component as it is on disk
  const fs::path relative = fs::path(path).lexically_normal().lexically_relative(fs::path(root).lexically_normal());
  if (relative.empty() || *relative.begin() == "..") {
    throw InputError(path + ": lies outside the " + what + " " + root);
  }
  fs::path walk = root;
  for (const fs::path& part : relative) {
    if (part == ".") continue;
    walk /= part;
    CheckEntry(root, walk.string(), what);
  }
  struct stat st {};
  if (::lstat(walk.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return;
  // everything below it; the iterator follows no link (directory_options::none), and each entry
  // is lstat'ed
  std::error_code ec;
  std::size_t count = 0;
  fs::recursive_directory_iterator it(walk, fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    if (++count > kMaxEntries) throw InputError(walk.string() + ": more than 5,000,000 entries inside the " + what + " " + root);
    CheckEntry(root, it->path().string(), what);
  }
  if (ec) throw InputError(walk.string() + ": cannot be listed inside the " + what + " " + root + ": " + ec.message());
}

}  // namespace xstiff
