#include "record/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/errors.h"

namespace xstiff {

namespace {

// Removes the temporary file and throws "cannot write PATH: <reason>" (err is errno).
[[noreturn]] void Fail(int fd, const std::string& temp, const std::string& path, int err) {
  if (fd >= 0) ::close(fd);
  ::unlink(temp.c_str());
  throw RunError("cannot write " + path + ": " + std::strerror(err));
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw RunError("cannot create folder " + target.parent_path().string() + ": " + ec.message());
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
}

}  // namespace xstiff
