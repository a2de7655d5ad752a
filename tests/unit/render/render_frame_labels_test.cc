// The 2D layer of a video frame (render/frame_overlay.h) without GL: every text placed (panel
// titles, tick labels, axis labels, caption) stays inside the frame and inside its panel or
// scene, and no two overlap (issue 15), at 640x480 and 1280x720, for one to four panels and
// axis ranges that used to run tick labels together; and the same bytes on any thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_overlay.h"
#include "render/phase_panels.h"
#include "render/mjv_figure.h"

namespace xstiff {
namespace {

// Joint j swings between lo[j] and hi[j] (rad) with a velocity amplitude vel[j] (rad/s).
struct Swings {
  std::vector<double> lo, hi, vel;
};

// The ranges of issue 15's unreadable panels: a Panda joint near -2.4 moving by 0.15, one
// moving by 1e-9, a velocity range of ±0.5, and a large range with long labels.
const Swings kIssueRanges{{-2.4, 0, -0.4, -1500}, {-2.25, 1e-9, 0.4, 2500}, {0.76, 2e-9, 0.45, 12000}};

StateTrajectory Orbits(const Swings& s, size_t samples) {
  StateTrajectory traj;
  traj.nq = traj.nv = static_cast<int>(s.lo.size());
  std::vector<double> q(traj.nq), qd(traj.nv);
  for (size_t k = 0; k < samples; ++k) {
    const double phase = 2 * 3.14159265358979 * k / (samples - 1);
    for (int j = 0; j < traj.nq; ++j) {
      q[j] = 0.5 * (s.lo[j] + s.hi[j]) + 0.5 * (s.hi[j] - s.lo[j]) * std::cos(phase);
      qd[j] = -s.vel[j] * std::sin(phase);
    }
    traj.Append(0.01 * k, q.data(), qd.data());
  }
  return traj;
}

// Column j's extremes of a (T x n) row-major array.
double ColumnMin(const std::vector<double>& v, int j, int n) {
  double lo = v[j];
  for (size_t k = j; k < v.size(); k += n) lo = std::min(lo, v[k]);
  return lo;
}
double ColumnMax(const std::vector<double>& v, int j, int n) {
  double hi = v[j];
  for (size_t k = j; k < v.size(); k += n) hi = std::max(hi, v[k]);
  return hi;
}

std::vector<PhaseJoint> JointsOf(const StateTrajectory& traj, int n) {
  std::vector<PhaseJoint> joints;
  for (int j = 0; j < n; ++j) {
    PhaseJoint pj;
    pj.name = "joint" + std::to_string(j + 1);
    pj.qposadr = pj.dofadr = j;
    pj.q_axis = AxisOf(traj.qpos.data() + j, traj.Size(), traj.nq, 5);
    pj.qdot_axis = AxisOf(traj.qvel.data() + j, traj.Size(), traj.nv, 5);
    pj.q_min = ColumnMin(traj.qpos, j, traj.nq);
    pj.q_max = ColumnMax(traj.qpos, j, traj.nq);
    pj.qdot_min = ColumnMin(traj.qvel, j, traj.nv);
    pj.qdot_max = ColumnMax(traj.qvel, j, traj.nv);
    joints.push_back(pj);
  }
  return joints;
}

PixelBox BoxOf(const mjrRect& r, int height) { return {r.left, height - (r.bottom + r.height), r.left + r.width, height - r.bottom}; }

// The overlay FrameRenderer makes for one view over the whole frame, with the longest caption
// (time, variant, force).
FrameOverlay OverlayOf(const std::vector<PhaseJoint>& joints, const StateTrajectory& traj, int width, int height) {
  const ViewLayout layout = LayoutView({0, 0, width, height}, static_cast<int>(joints.size()));
  FrameOverlay overlay;
  overlay.frame_height = height;
  for (size_t i = 0; i < joints.size(); ++i) {
    overlay.panels.push_back({&joints[i], &traj, traj.Size() / 2, BoxOf(layout.panels[i], height), Rgb{200, 100, 20}});
  }
  overlay.captions.push_back({BoxOf(layout.scene, height), {"t = 12.345 s", "uncoupled", "force 15.0 N, arrow 1 cm per N"}});
  return overlay;
}

TEST(FrameLabels, NoTextOverlapsOrLeavesItsPanelOrTheFrame) {
  const StateTrajectory traj = Orbits(kIssueRanges, 400);
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{1280, 720}}) {
    for (int n = 1; n <= 4; ++n) {
      // every choice of n joints out of the four ranges, by rotation
      for (int first = 0; first < 4; ++first) {
        std::vector<PhaseJoint> all = JointsOf(traj, 4), joints;
        for (int j = 0; j < n; ++j) joints.push_back(all[(first + j) % 4]);
        const FrameOverlay overlay = OverlayOf(joints, traj, width, height);
        Image image(width, height);
        std::vector<PlacedLabel> placed;
        PaintOverlay(overlay, image, &placed);
        const std::string where = std::to_string(width) + "x" + std::to_string(height) + ", " + std::to_string(n) +
                                  " panels from " + std::to_string(first);
        // titles, x and y tick labels (at least two each), the x label per panel; three caption lines
        EXPECT_GE(placed.size(), static_cast<size_t>(6 * n + 3)) << where;
        const PixelBox frame{0, 0, width, height};
        for (size_t a = 0; a < placed.size(); ++a) {
          EXPECT_TRUE(placed[a].box.Inside(frame)) << where << ": '" << placed[a].text << "' leaves the frame";
          bool in_region = placed[a].box.Inside(overlay.captions[0].scene);
          for (const PanelPaint& p : overlay.panels) in_region = in_region || placed[a].box.Inside(p.box);
          EXPECT_TRUE(in_region) << where << ": '" << placed[a].text << "' is not inside its panel or the scene";
          for (size_t b = a + 1; b < placed.size(); ++b) {
            EXPECT_FALSE(placed[a].box.Overlaps(placed[b].box))
                << where << ": '" << placed[a].text << "' overlaps '" << placed[b].text << "'";
          }
        }
      }
    }
  }
}

TEST(FrameLabels, TextScalesWithTheFrameHeight) {
  EXPECT_EQ(FrameTextPx(720), 20);
  EXPECT_EQ(FrameTextPx(480), 13);
  EXPECT_GT(FrameTickPx(720), FrameTickPx(480));
  // a tick label is never "-0"
  EXPECT_EQ(TickLabel(-1e-17, 2), "0.00");
  EXPECT_EQ(TickLabel(-0.25, 2), "-0.25");
}

// Issue 15's "0.000000001": a velocity of ±2·10⁻⁹ rad/s is labelled -2, 0, 2 under a unit
// of ×10⁻⁹ rad/s, at both sizes.
TEST(FrameLabels, TinyRangesAreLabelledInUnitsOfAPowerOfTen) {
  const StateTrajectory traj = Orbits(kIssueRanges, 400);
  const std::vector<PhaseJoint> joints = {JointsOf(traj, 4)[1]};
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{1280, 720}}) {
    Image image(width, height);
    std::vector<PlacedLabel> placed;
    PaintOverlay(OverlayOf(joints, traj, width, height), image, &placed);
    bool unit = false;
    for (const PlacedLabel& l : placed) {
      unit = unit || l.text.find("[×10⁻⁹ rad/s]") != std::string::npos;
      EXPECT_EQ(l.text.find("0.0000"), std::string::npos) << "'" << l.text << "' at " << width << "x" << height;
    }
    EXPECT_TRUE(unit) << width << "x" << height << ": the factor is not stated";
  }
}

TEST(FrameLabels, TheSameOverlayPaintsTheSameBytesOnAnyThread) {
  const StateTrajectory traj = Orbits(kIssueRanges, 400);
  const std::vector<PhaseJoint> joints = JointsOf(traj, 3);
  const FrameOverlay overlay = OverlayOf(joints, traj, 1280, 720);
  Image here(1280, 720), there(1280, 720);
  PaintOverlay(overlay, here);
  std::thread([&] { PaintOverlay(overlay, there); }).join();
  EXPECT_TRUE(here == there);
  EXPECT_FALSE(IsUniform(here));
}

}  // namespace
}  // namespace xstiff
