#include "batch/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace xstiff {

Progress::Progress(size_t total, bool live) : total_(total), live_(live), start_(std::chrono::steady_clock::now()) {}

bool Progress::TerminalWantsLive() { return ::isatty(STDERR_FILENO) && std::getenv("CI") == nullptr; }

void Progress::Finished(const std::string& line, bool ok) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  failed_ += ok ? 0 : 1;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!live_) {
    std::fprintf(stderr, "[%zu/%zu] %s %s\n", done_, total_, ok ? "ok  " : "FAIL", line.c_str());
    return;
  }
  const double eta = done_ ? elapsed / done_ * (total_ - done_) : 0;
  const int width = 30;
  const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  if (!ok) std::fprintf(stderr, "\r\033[KFAIL %s\n", line.c_str());
  std::fprintf(stderr, "\r\033[K[%s] %zu/%zu  %zu failed  %.1f s elapsed  ~%.1f s left", bar.c_str(), done_, total_,
               failed_, elapsed, eta);
  std::fflush(stderr);
}

void Progress::Note(const std::string& line) {
  if (line.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, live_ ? "\r\033[K%s\n" : "%s\n", line.c_str());  // live: the bar is drawn again at the next run
}

void Progress::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (live_) std::fprintf(stderr, "\n");
}

}  // namespace xstiff
