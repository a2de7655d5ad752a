// `interactions:` — the virtual human (paper §3.1-3.4): a push, a hand guiding the end effector
// along a path, a hand holding a joint. Plain data, parsed by interactions_section.cc.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/enum_names.h"

namespace xstiff {

using Vec3 = std::array<double, 3>;

enum class PushProfile { kHalfSine, kConstant };  // F = peak·sin(π s) | F = peak, s = (t − start)/duration
inline constexpr EnumName<PushProfile> kPushProfileNames[] = {{PushProfile::kHalfSine, "half_sine"},
                                                              {PushProfile::kConstant, "constant"}};
enum class GuidePath { kEllipse, kLine };
inline constexpr EnumName<GuidePath> kGuidePathNames[] = {{GuidePath::kEllipse, "ellipse"}, {GuidePath::kLine, "line"}};
enum class GuidePlane { kXY, kXZ, kYZ };  // the ellipse's plane: (u, v) = the two named world axes
inline constexpr EnumName<GuidePlane> kGuidePlaneNames[] = {
    {GuidePlane::kXY, "xy"}, {GuidePlane::kXZ, "xz"}, {GuidePlane::kYZ, "yz"}};
enum class TriggerEvent { kTime, kVelocityPeak, kZeroCrossing };
inline constexpr EnumName<TriggerEvent> kTriggerEventNames[] = {{TriggerEvent::kTime, "time"},
                                                                {TriggerEvent::kVelocityPeak, "velocity_peak"},
                                                                {TriggerEvent::kZeroCrossing, "zero_crossing"}};

// A force along a fixed direction at a site (or a body's origin): §3.2 "pushing along a line".
struct PushSpec {
  std::string site = "ee";              // where the force acts (or `body`)
  std::string body;                     // a body name instead of a site; its origin is the point
  Vec3 direction = {1, 0, 0};           // world frame, normalised by the parser
  double peak = 10;                     // N
  double start = 0;                     // s
  double duration = 0.2;                // s
  PushProfile profile = PushProfile::kHalfSine;
};

// The human's hand as a spring-damper between a moving target and the site: §3.3 (ellipse) and
// §3.1 (slingshot: draw back along a line, hold, let go).
struct GuideSpec {
  std::string site = "ee";
  GuidePath path = GuidePath::kEllipse;
  double start = 0;                     // s
  double stiffness = 300;               // N/m
  double damping = 30;                  // N·s/m, on the velocity relative to the target
  double ramp = 0.2;                    // s, the force fades in after start and out before release
  // ellipse: target = c + a·cos φ·u + b·sin φ·v, φ = 2π(t − start)/period
  std::optional<Vec3> centre;           // m, world; default: the site at start, minus a·u
  std::array<double, 2> semi_axes = {0.05, 0.03};  // m (a along u, b along v)
  GuidePlane plane = GuidePlane::kXZ;
  double period = 2;                    // s
  double cycles = 2;                    // periods before release
  // line: target = p(start) + s(t)·offset, s rising smoothly 0 → 1 over `draw`, then `hold`
  Vec3 offset = {-0.05, 0, 0};          // m
  double draw = 0.5;                    // s
  double hold = 0.3;                    // s
};

// When a hold grabs: at a time, or at an event of an active joint after a time.
struct TriggerSpec {
  TriggerEvent event = TriggerEvent::kTime;
  std::string joint;                    // the joint watched (events only; must be active)
  double after = 0;                     // s: the trigger time (time) or the earliest time (events)
};

// A spring-damper grabbing a joint where it is when triggered: §3.4 "holding the joint".
struct HoldSpec {
  std::string joint;
  TriggerSpec trigger;
  double duration = 0.3;                // s
  double stiffness = 300;               // N·m/rad
  double damping = 30;                  // N·m·s/rad
  double ramp = 0.05;                   // s, grip tightening / loosening
};

// One row of a replay file: from `time` on (until the next row) the force `force` (N, world)
// acts at `point` (m, in the frame of `body`). A zero force is a hand that let go.
struct ReplayRow {
  double time = 0;                      // s
  std::string body;
  Vec3 point = {0, 0, 0};               // m, body frame
  Vec3 force = {0, 0, 0};               // N, world frame
};

// A recorded hand replayed tick by tick (a trial of `xstiff view --record`, or a file written by
// hand): the rows of `file`, a CSV with the header time,body,point:x|y|z,f_ext:x|y|z.
struct ReplaySpec {
  std::string file;                     // as resolved: relative to the scenario's folder
  std::vector<ReplayRow> rows;          // read and checked by the loader, times increasing
};

using InteractionSpec = std::variant<PushSpec, GuideSpec, HoldSpec, ReplaySpec>;

}  // namespace xstiff
