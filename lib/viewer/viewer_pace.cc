#include "viewer/viewer_pace.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace xstiff {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void ViewerPace::AddAdvance(double wall, double simulated, double physics, double dropped) {
  window_.push_back({wall, simulated, physics, dropped, 0, 0, 0});
  physics_total_ += physics;
  simulated_total_ += simulated;
  Trim();
}

void ViewerPace::AddDraw(double seconds) {
  if (window_.empty()) window_.emplace_back();
  ++window_.back().frames;
  window_.back().draw += seconds;
}

void ViewerPace::AddSkip() {
  if (window_.empty()) window_.emplace_back();
  ++window_.back().skips;
  ++skipped_;
}

// keeps the newest samples that span at least one wall second
void ViewerPace::Trim() {
  double wall = 0;
  for (const Sample& s : window_) wall += s.wall;
  while (window_.size() > 1 && wall - window_.front().wall >= 1.0) {
    wall -= window_.front().wall;
    window_.pop_front();
  }
}

ViewerPace::Sample ViewerPace::WindowTotals() const {
  Sample sum;
  for (const Sample& s : window_) {
    sum.wall += s.wall;
    sum.simulated += s.simulated;
    sum.physics += s.physics;
    sum.dropped += s.dropped;
    sum.frames += s.frames;
    sum.skips += s.skips;
    sum.draw += s.draw;
  }
  return sum;
}

double ViewerPace::real_time_factor() const {
  const Sample sum = WindowTotals();
  return sum.wall > 0 ? sum.simulated / sum.wall : kNaN;
}

double ViewerPace::physics_cost() const {
  const Sample sum = WindowTotals();
  return sum.simulated > 0 ? sum.physics / sum.simulated : kNaN;
}

double ViewerPace::physics_cost_total() const {
  return simulated_total_ > 0 ? physics_total_ / simulated_total_ : kNaN;
}

double ViewerPace::draw_seconds() const {
  const Sample sum = WindowTotals();
  return sum.frames > 0 ? sum.draw / sum.frames : kNaN;
}

double ViewerPace::frames_per_second() const {
  const Sample sum = WindowTotals();
  return sum.wall > 0 ? sum.frames / sum.wall : 0;
}

bool ViewerPace::dropped() const {
  for (const Sample& s : window_) {
    if (s.dropped > 0) return true;
  }
  return false;
}

PaceLimit ViewerPace::limit(double speed) const {
  // stepping alone takes longer than the clock gives it: no drawing less often would help
  if (physics_cost() * speed >= 1) return PaceLimit::kPhysics;
  return WindowTotals().skips > 0 || dropped() ? PaceLimit::kDrawing : PaceLimit::kNone;
}

std::string PaceText(const ViewerPace& pace, double speed) {
  const double rtf = pace.real_time_factor();
  char text[200];
  char factor[32];
  if (std::isnan(rtf)) {
    std::snprintf(factor, sizeof factor, "x-");
  } else {
    std::snprintf(factor, sizeof factor, "x%.2f", rtf);
  }
  const char* slow = speed != 1 ? "  (slow motion)" : "";
  switch (pace.limit(speed)) {
    case PaceLimit::kPhysics:
      std::snprintf(text, sizeof text, "BEHIND %s: physics cannot keep up (%.2f s of stepping a simulated s)%s",
                    factor, pace.physics_cost(), slow);
      break;
    case PaceLimit::kDrawing:
      if (pace.dropped()) {
        std::snprintf(text, sizeof text, "BEHIND %s: drawing is slow (%.0f ms a frame; physics %.2f s a simulated s)%s",
                      factor, 1e3 * pace.draw_seconds(), pace.physics_cost(), slow);
      } else {
        std::snprintf(text, sizeof text, "%s  %.0f fps: drawing %.0f ms a frame, frames skipped for the physics%s",
                      factor, pace.frames_per_second(), 1e3 * pace.draw_seconds(), slow);
      }
      break;
    case PaceLimit::kNone:
      // real time kept, but a person sees few frames: say what they cost, so a slow drawing is
      // never taken for slow physics
      if (pace.frames_per_second() > 0 && pace.frames_per_second() < kFewFramesPerSecond) {
        std::snprintf(text, sizeof text, "%s  %.0f fps: drawing %.0f ms a frame%s", factor, pace.frames_per_second(),
                      1e3 * pace.draw_seconds(), slow);
      } else {
        std::snprintf(text, sizeof text, "%s%s", factor, slow);
      }
      break;
  }
  return text;
}

}  // namespace xstiff
