// Progress of a batch: on a terminal a live bar (runs done/total, elapsed, estimate) redrawn in
// place on stderr; in CI (no TTY, or CI set) one plain line per finished run.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace xstiff {

class Progress {
 public:
  Progress(size_t total, bool live);
  // Thread-safe; `line` describes the finished run.
  void Finished(const std::string& line, bool ok);
  // Thread-safe; a line a run left for the console (RunResult::notes), printed as it is.
  void Note(const std::string& line);
  void Close();

  // Live only on a TTY without CI set.
  static bool TerminalWantsLive();

 private:
  size_t total_, done_ = 0, failed_ = 0;
  bool live_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace xstiff
