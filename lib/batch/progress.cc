#include "batch/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace xstiff {

Progress::Progress(size_t total, bool live, bool live_frames)
    : total_(total), live_(live), live_frames_(live_frames), start_(std::chrono::steady_clock::now()) {}

std::string FrameProgressText(const std::string& what, size_t done, size_t total, double seconds) {
  char text[320];
  if (done == 0 || !(seconds > 0)) {
    std::snprintf(text, sizeof text, "frames %.200s: %zu/%zu", what.c_str(), done, total);
    return text;
  }
  const double rate = done / seconds;
  const double left = (total > done ? total - done : 0) / rate;
  std::snprintf(text, sizeof text, "frames %.200s: %zu/%zu, %.1f frames/s, ~%.0f s left", what.c_str(), done, total, rate,
                left);
  return text;
}

// the frames line off the terminal, before a line that stays
void Progress::ClearFrameLine() {
  if (!frame_line_) return;
  std::fprintf(stderr, "\r\033[K");
  frame_line_ = false;
}

void Progress::Frames(const std::string& what, size_t done, size_t total) {
  if (!live_frames_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  auto start = sequence_start_.emplace(what, now).first;
  if (done >= total) {  // its last frame: the line goes, the run's own line follows
    sequence_start_.erase(start);
    ClearFrameLine();
    std::fflush(stderr);
    return;
  }
  // a redraw per frame would cost a terminal write per frame: five a second are enough to read
  if (frame_line_ && now - frame_drawn_ < std::chrono::milliseconds(200)) return;
  frame_drawn_ = now;
  const double seconds = std::chrono::duration<double>(now - start->second).count();
  std::fprintf(stderr, "\r\033[K%s", FrameProgressText(what, done, total, seconds).c_str());
  std::fflush(stderr);
  frame_line_ = true;
}

bool Progress::TerminalWantsLive() { return ::isatty(STDERR_FILENO) && std::getenv("CI") == nullptr; }

void Progress::Finished(const std::string& line, bool ok) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  failed_ += ok ? 0 : 1;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  ClearFrameLine();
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
  ClearFrameLine();
  std::fprintf(stderr, live_ ? "\r\033[K%s\n" : "%s\n", line.c_str());  // live: the bar is drawn again at the next run
}

void Progress::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearFrameLine();
  if (live_) std::fprintf(stderr, "\n");
}

}  // namespace xstiff
