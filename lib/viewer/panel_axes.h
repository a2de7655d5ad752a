// The live phase panels' axes (viewer_window.cc draws them): fixed, never rescaled to each
// frame's data. One rule for every panel, so the joints can be compared by eye:
//   - x is q − q̂0 (rad), y is q̇ (rad/s); each axis runs over ±L, the same L on every panel;
//   - L starts at a floor (kPanelFloorQ, kPanelFloorQd: the size of the paper's 15 N push's
//     orbits, a few degrees) and only grows, to the next 1-2-5 value above the largest |value|
//     the run has reached, so it changes a handful of times in a run, not every frame;
//   - a new run (reset, variant switch) starts from the floor again.
#pragma once

namespace xstiff {

inline constexpr double kPanelFloorQ = 0.05;   // rad
inline constexpr double kPanelFloorQd = 0.2;   // rad/s

// The smallest 1·10^k, 2·10^k or 5·10^k at or above v (> 0).
double NiceCeiling(double v);

struct PanelAxes {
  double q = kPanelFloorQ;    // rad: x runs over ±q
  double qd = kPanelFloorQd;  // rad/s: y runs over ±qd
  // widens the axes (never narrows them) to hold |q − q̂0| = q_abs and |q̇| = qd_abs
  void Cover(double q_abs, double qd_abs);
};

}  // namespace xstiff
