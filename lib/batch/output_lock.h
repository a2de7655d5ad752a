// One writer per output folder. `run`, `check --out`, `batch`, `merge`, `report` and `view --record` hold an advisory lock
// (flock, exclusive) on the --out folder itself for as long as they write into it; a second
// command given the same folder does not wait: it exits 2 at once with a message naming the
// folder, before it writes anything (docs/batch.md, "One writer per output folder"). The lock
// is on the folder, not a file in it, so the outputs stay as they were; it goes with the
// process (a killed batch leaves no stale lock), and worker processes do not inherit it.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

class OutputLock {
 public:
  // Makes `dir` if it is missing, then locks it; InputError if another process holds it (or the
  // folder cannot be made or opened). The folders it made are removed again when they are still
  // empty at the end: a command refused after the lock (a link found, bad input) writes nothing.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
  std::vector<std::string> made_;  // the folders this lock made, outermost first
  void RemoveEmptyMade();
};

}  // namespace xstiff
