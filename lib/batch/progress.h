// Progress of a batch: on a terminal a live bar (runs done/total, elapsed, estimate) redrawn in
// place on stderr; in CI (no TTY, or CI set) one plain line per finished run. With frames live
// (--render on a terminal), one line redrawn in place while frames are drawn: frames done of
// all, frames per second, time left; it is cleared before any other line is printed, and
// without a terminal nothing is printed for frames at all.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace xstiff {

// The frames line: "frames fig03_04_push/coupled: 120/241, 30.0 frames/s, ~4 s left", from the
// frames done of `total` in `seconds` of wall time (no rate, no time left before 1 frame).
std::string FrameProgressText(const std::string& what, size_t done, size_t total, double seconds);

class Progress {
 public:
  Progress(size_t total, bool live, bool live_frames = false);
  // Thread-safe; `line` describes the finished run.
  void Finished(const std::string& line, bool ok);
  // Thread-safe; a line a run left for the console (RunResult::notes), printed as it is.
  void Note(const std::string& line);
  void Close();
  // Thread-safe; frames `done` of `total` of a sequence (RenderRequest::progress). Nothing
  // unless live_frames; redrawn at most every 0.2 s, and cleared after a sequence's last frame.
  void Frames(const std::string& what, size_t done, size_t total);
  bool live_frames() const { return live_frames_; }

  // Live only on a TTY without CI set.
  static bool TerminalWantsLive();

 private:
  size_t total_, done_ = 0, failed_ = 0;
  bool live_;
  bool live_frames_;
  bool frame_line_ = false;  // a frames line is on the terminal now (cleared before other lines)
  std::chrono::steady_clock::time_point start_, frame_drawn_;
  std::map<std::string, std::chrono::steady_clock::time_point> sequence_start_;  // by `what`
  void ClearFrameLine();
  std::mutex mutex_;
};

}  // namespace xstiff
