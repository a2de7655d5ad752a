// Phase-plot panels: one per joint, q against q̇, the orbit drawn from the first sample up
// to the current one, the current point marked. Axes are fixed from the whole trajectory so
// a video does not rescale while the orbit grows.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/mjv_figure.h"
#include "render/state_trajectory.h"

namespace xstiff {

struct PhaseJoint {
  std::string name;
  int qposadr = 0;
  int dofadr = 0;
  bool angular = true;  // hinge: rad, rad/s; slide: m, m/s
  Axis q_axis;
  Axis qdot_axis;
  // the Plottable values' range over the whole trajectory, before rounding to ticks (the
  // frames' panels choose their own tick count from it)
  double q_min = 0, q_max = 0, qdot_min = 0, qdot_max = 0;
};

// The joints to plot: those named (throws on an unknown or multi-dof joint), or, if `names`
// is empty, every hinge and slide joint up to `max_default`.
std::vector<PhaseJoint> PhaseJoints(const mjModel* m, const StateTrajectory& traj,
                                    const std::vector<std::string>& names, int max_default = 4);

// Fills `fig` for joint `j` with samples [0, upto]. Line 0 is the orbit in `rgb`, line 1 the
// current-point marker. `in_frame` selects the thinner-lined style for video frames.
void FillPhaseFigure(const PhaseJoint& j, const StateTrajectory& traj, size_t upto, const float rgb[3],
                     bool in_frame, mjvFigure& fig);

// Where a view's scene and its panels go inside `viewport` (GL coordinates, rows from the
// bottom): scene and panels tile the viewport, no overlap (no panel hides the motion) and no
// empty area. A wide viewport gets panel columns on the right (up to three panels per
// column, each column the full height); a narrow one (a half of the compare layout) panel
// rows at the bottom (each row the full width).
struct ViewLayout {
  mjrRect scene;
  std::vector<mjrRect> panels;
};
ViewLayout LayoutView(const mjrRect& viewport, int n_panels);

}  // namespace xstiff
