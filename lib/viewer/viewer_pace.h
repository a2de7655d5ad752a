// The viewer's pace over the last second: how much simulated time each wall second brought,
// what the stepping cost (physics) and what the drawing cost, measured apart so that "behind"
// can say which of the two is slow. No clock in here: the session and the window hand in the
// seconds they measured, so a test can hand in any numbers.
//
// The rule the session and the window follow (docs/viewer.md, "Real time, honestly"):
//   - physics is owed the wall time times the speed and catches up on it; while it owes, the
//     window skips drawing (at most kMaxDrawGap between two frames), so a slow drawing costs
//     frames, not simulated time;
//   - only what is owed beyond kMaxLag is dropped: then the session is behind, and the cause
//     is physics when stepping one simulated second takes a wall second or more (it could not
//     keep up even without drawing), else drawing (a frame takes longer than kMaxLag).
#pragma once

#include <deque>
#include <string>

namespace xstiff {

inline constexpr double kMaxLag = 1.0;       // s of simulated time physics may owe before it drops
inline constexpr double kMaxDrawGap = 0.5;   // s of wall time between two frames at most
inline constexpr double kFewFramesPerSecond = 10;  // below it the status line says what a frame costs

// What is slow, if anything: nothing, drawing or physics.
enum class PaceLimit { kNone, kDrawing, kPhysics };

class ViewerPace {
 public:
  // one Advance: wall seconds of the clock it was given, simulated seconds it stepped, wall
  // seconds the stepping took, simulated seconds it dropped
  void AddAdvance(double wall, double simulated, double physics, double dropped);
  // one frame drawn, and the wall seconds it took
  void AddDraw(double seconds);
  void AddSkip();  // one frame not drawn: physics owed time

  double real_time_factor() const;   // simulated / wall seconds, last second; NaN before any
  double physics_cost() const;       // wall seconds stepping per simulated second; NaN before any step
  double physics_cost_total() const;  // the same over the whole session
  double draw_seconds() const;       // per frame drawn, last second; NaN before any
  double frames_per_second() const;  // frames drawn per wall second, last second
  bool dropped() const;              // simulated time was dropped in the last second
  long skipped() const { return skipped_; }  // frames not drawn over the session
  // which is slow at `speed` (1 or slow motion): physics when stepping cannot keep up with
  // the clock alone, drawing when frames were skipped or time dropped while physics could
  PaceLimit limit(double speed) const;

 private:
  struct Sample {
    double wall = 0, simulated = 0, physics = 0, dropped = 0;
    int frames = 0, skips = 0;
    double draw = 0;
  };
  void Trim();
  Sample WindowTotals() const;  // every field summed over the window
  std::deque<Sample> window_;  // the last second of Advances, each with the frames drawn after it
  long skipped_ = 0;
  double physics_total_ = 0, simulated_total_ = 0;  // s, over the session
};

// The status line's real-time value: "x1.00", "x1.00  5 fps: drawing 190 ms a frame" (real
// time kept, few frames), "x1.00  4 fps: drawing 250 ms a frame, frames skipped for the physics", "BEHIND x0.62: drawing is slow (1400 ms a frame; physics 0.07 s a
// simulated s)", "BEHIND x0.80: physics cannot keep up (1.25 s of stepping a simulated s)".
std::string PaceText(const ViewerPace& pace, double speed);

}  // namespace xstiff
