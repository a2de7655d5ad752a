#include "record/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "common/errors.h"

namespace xstiff {

namespace {

// Removes the temporary file and throws "cannot write PATH: <reason>" (err is errno).
[[noreturn]] void Fail(int fd, const std::string& temp, const std::string& path, int err) {
  if (fd >= 0) ::close(fd);
  ::unlink(temp.c_str());
  throw RunError("cannot write " + path + ": " + std::strerror(err));
}

// fsync of the folder that holds `path` (a file or a folder): a rename or a new folder is an
// entry in its parent, kept across a power loss only once the parent is flushed (the file's
// own fsync covers its bytes, not its name).
void SyncFolderOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw RunError("cannot open folder " + folder + " to flush " + path + ": " + std::strerror(errno));
  // EINVAL: a file system that cannot sync folders (some FUSE, tmpfs in old kernels): nothing to flush
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    throw RunError("cannot flush folder " + folder + " holding " + path + ": " + std::strerror(err));
  }
  ::close(fd);
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  // the rename below replaces whatever has the final name: a device, FIFO or socket there is
  // refused, never replaced (as root a rename onto /dev/null would succeed); a symlink is
  // replaced itself, never its target, and a folder makes the rename fail
  struct stat existing {};
  if (::lstat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode) && !S_ISLNK(existing.st_mode) &&
      !S_ISDIR(existing.st_mode)) {
    throw RunError("cannot write " + path + ": a device, FIFO or socket has that name; it is not replaced");
  }
  if (target.has_parent_path()) {
    // the folders made here are entries in their parents: flushed too, top down
    std::vector<fs::path> made;
    for (fs::path p = target.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      made.insert(made.begin(), p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw RunError("cannot create folder " + target.parent_path().string() + ": " + ec.message());
    for (const fs::path& folder : made) SyncFolderOf(folder.string());
  }
  // process id and a counter: two threads of one batch never share a temporary name
  static std::atomic<unsigned> counter{0};
  const std::string temp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError("cannot write " + path + ": " + std::strerror(errno));
  // every call's result is checked: a full disk or a file-size limit (EFBIG; SIGXFSZ is
  // ignored by main) shows up in write, or only in fsync/close on some file systems
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) Fail(fd, temp, path, errno);
    if (n == 0) Fail(fd, temp, path, ENOSPC);  // no progress on a regular file: treat as full
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) Fail(fd, temp, path, errno);
  if (::close(fd) != 0) Fail(-1, temp, path, errno);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw RunError("cannot rename " + temp + " to " + path + ": " + std::strerror(err));
  }
  SyncFolderOf(path);
}

}  // namespace xstiff
