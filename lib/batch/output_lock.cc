#include "batch/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/errors.h"

namespace xstiff {

OutputLock::OutputLock(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path p = fs::path(dir).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    if (p.filename().empty() || p == p.parent_path()) break;
    made_.insert(made_.begin(), p.string());
  }
  fs::create_directories(dir, ec);
  if (ec) {
    RemoveEmptyMade();
    throw InputError(dir + ": cannot make the output folder: " + ec.message());
  }
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    const int error = errno;
    RemoveEmptyMade();
    throw InputError(dir + ": cannot open the output folder: " + std::strerror(error));
  }
  int result = 0;
  do {
    result = ::flock(fd_, LOCK_EX | LOCK_NB);
  } while (result != 0 && errno == EINTR);
  if (result != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw InputError(dir + ": another xstiff command (run, check, batch, merge, report or view) is writing into this output "
                       "folder; two writers would mix their runs' files. Wait for it to finish, or give another --out");
    }
    throw InputError(dir + ": cannot lock the output folder: " + std::strerror(error));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
  RemoveEmptyMade();
}

void OutputLock::RemoveEmptyMade() {
  std::error_code ec;
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
    if (!std::filesystem::is_empty(*it, ec) || ec) return;  // outputs were written: kept
    std::filesystem::remove(*it, ec);
  }
}

}  // namespace xstiff
