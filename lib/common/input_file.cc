#include "common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "common/errors.h"

namespace xstiff {
namespace {

// What a file that is not a regular file is, for the message.
const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void Refuse(const InputFileRequest& r, const std::string& why) {
  throw InputError(r.path + ": the " + r.what + " " + why);
}

// open(2) and stat(2) failures in words a user can act on.
[[noreturn]] void RefuseErrno(const InputFileRequest& r, int err) {
  switch (err) {
    case ENOENT: Refuse(r, "does not exist");
    case EACCES: Refuse(r, "cannot be read: permission denied");
    case ELOOP: Refuse(r, "cannot be opened: too many levels of symbolic links (a symlink loop?)");
    case ENOTDIR: Refuse(r, "cannot be opened: a part of the path is not a folder");
    case ENAMETOOLONG: Refuse(r, "cannot be opened: the path is too long");
    case ENXIO: Refuse(r, "cannot be opened: no such device (a socket or a device without a driver)");
    default: Refuse(r, std::string("cannot be opened: ") + std::strerror(err));
  }
}

void RequireRegular(const InputFileRequest& r, const struct stat& st) {
  if (!S_ISREG(st.st_mode)) Refuse(r, std::string("is ") + KindOf(st.st_mode) + "; expected a regular file");
}

[[noreturn]] void RefuseSize(const InputFileRequest& r, const std::string& size) {
  Refuse(r, "is " + size + "; the limit is " + ByteSize(r.max_bytes));
}

// Closes the descriptor on every path out of ReadInputFile.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

void RefuseNul(const InputFileRequest& r, const std::string& bytes) {
  const size_t at = bytes.find('\0');
  if (at == std::string::npos) return;
  size_t line = 1, line_start = 0;
  for (size_t i = 0; i < at; ++i) {
    if (bytes[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  throw InputError(r.path + ":" + std::to_string(line) + ":" + std::to_string(at - line_start + 1) + ": the " +
                   r.what + " contains a NUL byte; expected text");
}

}  // namespace

std::string ByteSize(std::size_t bytes) {
  char text[64];
  if (bytes < 1024) {
    std::snprintf(text, sizeof text, "%zu bytes", bytes);
  } else if (bytes < (1u << 20)) {
    std::snprintf(text, sizeof text, "%.3g KiB", bytes / 1024.0);
  } else {
    std::snprintf(text, sizeof text, "%.3g MiB", bytes / (1024.0 * 1024.0));
  }
  return text;
}

void CheckInputPath(const std::string& path, const std::string& what) {
  if (path.empty()) throw InputError("the " + what + " path is empty; expected a file name");
  const size_t nul = path.find('\0');
  if (nul != std::string::npos) {
    throw InputError("the " + what + " path '" + path.substr(0, nul) + "\\0" + path.substr(nul + 1) +
                     "' contains a NUL byte (at character " + std::to_string(nul + 1) + "); expected a file name");
  }
}

std::string ReadInputFile(const InputFileRequest& r) {
  CheckInputPath(r.path, r.what);

  // refuse a FIFO, device or folder before opening it: opening a device can have effects
  struct stat before {};
  if (::stat(r.path.c_str(), &before) != 0) RefuseErrno(r, errno);
  RequireRegular(r, before);
  if (static_cast<std::uintmax_t>(before.st_size) > r.max_bytes) {
    RefuseSize(r, std::to_string(static_cast<std::uintmax_t>(before.st_size)) + " bytes");
  }

  // O_NONBLOCK: if the path became a FIFO since the stat, open returns at once (and the fstat
  // below refuses it); on a regular file it changes nothing
  Fd file{::open(r.path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) RefuseErrno(r, errno);
  struct stat opened {};
  if (::fstat(file.fd, &opened) != 0) RefuseErrno(r, errno);
  RequireRegular(r, opened);

  // at most max_bytes + 1: one byte more than allowed proves the file too big, whatever
  // st_size said (0 for /proc files, or a file that grows while it is read)
  std::string bytes;
  const size_t cap = r.max_bytes + 1;
  bytes.resize(std::min<std::uintmax_t>(cap, static_cast<std::uintmax_t>(opened.st_size) + 1));
  size_t done = 0;
  for (;;) {
    if (done == bytes.size()) {
      if (bytes.size() >= cap) break;
      bytes.resize(std::min(cap, 2 * bytes.size() + 4096));
    }
    const ssize_t n = ::read(file.fd, &bytes[done], bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) Refuse(r, std::string("cannot be read: ") + std::strerror(errno));
    if (n == 0) break;
    done += static_cast<size_t>(n);
  }
  bytes.resize(done);
  if (done > r.max_bytes) RefuseSize(r, "more than " + ByteSize(r.max_bytes));
  if (r.content == InputContent::kText) RefuseNul(r, bytes);
  return bytes;
}

}  // namespace xstiff
