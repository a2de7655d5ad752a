#include "render/phase_panels.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "common/errors.h"

namespace xstiff {
namespace {

PhaseJoint MakeJoint(const mjModel* m, const StateTrajectory& traj, int id) {
  PhaseJoint j;
  const char* name = mj_id2name(m, mjOBJ_JOINT, id);
  j.name = name ? name : "joint " + std::to_string(id);
  j.qposadr = m->jnt_qposadr[id];
  j.dofadr = m->jnt_dofadr[id];
  j.angular = m->jnt_type[id] == mjJNT_HINGE;
  j.q_axis = AxisOf(traj.qpos.data() + j.qposadr, traj.Size(), traj.nq, 5);
  j.qdot_axis = AxisOf(traj.qvel.data() + j.dofadr, traj.Size(), traj.nv, 5);
  return j;
}

bool SingleDof(const mjModel* m, int id) {
  return m->jnt_type[id] == mjJNT_HINGE || m->jnt_type[id] == mjJNT_SLIDE;
}

}  // namespace

std::vector<PhaseJoint> PhaseJoints(const mjModel* m, const StateTrajectory& traj,
                                    const std::vector<std::string>& names, int max_default) {
  std::vector<PhaseJoint> joints;
  if (names.empty()) {
    for (int id = 0; id < m->njnt && static_cast<int>(joints.size()) < max_default; ++id) {
      if (SingleDof(m, id)) joints.push_back(MakeJoint(m, traj, id));
    }
    return joints;
  }
  for (const std::string& name : names) {
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0) throw InputError("phase plot joint '" + name + "' not in the model");
    if (!SingleDof(m, id)) {
      throw InputError("phase plot joint '" + name +
                                  "' is a free or ball joint; pick a hinge or slide joint");
    }
    joints.push_back(MakeJoint(m, traj, id));
  }
  return joints;
}

void FillPhaseFigure(const PhaseJoint& j, const StateTrajectory& traj, size_t upto, const float rgb[3],
                     bool in_frame, mjvFigure& fig) {
  PaperStyle(fig, in_frame);
  // single spaces only: MuJoCo splits a title at two or more spaces into subplot titles
  char title[128];
  char xlabel[64];
  std::snprintf(title, sizeof(title), "%s: qdot [%s]", j.name.c_str(),
                j.angular ? "rad/s" : "m/s");
  std::snprintf(xlabel, sizeof(xlabel), "q [%s]", j.angular ? "rad" : "m");
  // a frame's panel is a few hundred pixels wide: three ticks a side, or the labels of five
  // ("-2.45 -2.4 -2.35 -2.3 -2.25") run into each other (issue 15)
  const Axis q_axis = in_frame ? NiceAxis(j.q_axis.lo, j.q_axis.hi, 3) : j.q_axis;
  const Axis qdot_axis = in_frame ? NiceAxis(j.qdot_axis.lo, j.qdot_axis.hi, 3) : j.qdot_axis;
  SetAxes(fig, q_axis, qdot_axis, title, xlabel);
  const size_t n = std::min(upto + 1, traj.Size());
  SetLine(fig, 0, traj.qpos.data() + j.qposadr, traj.nq, traj.qvel.data() + j.dofadr, traj.nv, n,
          rgb, j.name.c_str());
  SetMarker(fig, 1, traj.Qpos(n - 1)[j.qposadr], traj.Qvel(n - 1)[j.dofadr], q_axis, qdot_axis, kMarkerRgb);
}

ViewLayout LayoutView(const mjrRect& viewport, int n_panels) {
  ViewLayout layout;
  layout.scene = viewport;
  if (n_panels <= 0) return layout;
  const int vw = viewport.width, vh = viewport.height;
  if (vw >= 1.2 * vh) {
    // column mode: panels about square, the column at most 30 % of the width
    const int rows = std::min(n_panels, 3);
    const int cols = (n_panels + rows - 1) / rows;
    const int w = std::min(static_cast<int>(1.1 * vh / rows), static_cast<int>(0.3 * vw / cols));
    const int h = std::min(vh / rows, static_cast<int>(1.1 * w));
    layout.scene.width = vw - cols * w;
    for (int i = 0; i < n_panels; ++i) {
      const int col = i / rows, row = i % rows;
      layout.panels.push_back({viewport.left + layout.scene.width + col * w,
                               viewport.bottom + vh - (row + 1) * h, w, h});
    }
    // below the panels of each column (the last column may hold fewer)
    for (int col = 0; col < cols; ++col) {
      const int in_col = std::min(rows, n_panels - col * rows);
      const int free = vh - in_col * h;
      if (free > 0) {
        layout.blank.push_back({viewport.left + layout.scene.width + col * w, viewport.bottom, w, free});
      }
    }
  } else {
    // row mode: up to three panels side by side, the strip at most 40 % of the height
    const int cols = std::min(n_panels, 3);
    const int rows = (n_panels + cols - 1) / cols;
    const int w = vw / cols;
    const int h = std::min(static_cast<int>(0.9 * w), static_cast<int>(0.4 * vh / rows));
    layout.scene.bottom = viewport.bottom + rows * h;
    layout.scene.height = vh - rows * h;
    for (int i = 0; i < n_panels; ++i) {
      const int row = i / cols, col = i % cols;
      layout.panels.push_back({viewport.left + col * w,
                               viewport.bottom + (rows - 1 - row) * h, w, h});
    }
    // right of the panels of each row (integer division remainder, a short last row)
    for (int row = 0; row < rows; ++row) {
      const int in_row = std::min(cols, n_panels - row * cols);
      const int free = vw - in_row * w;
      if (free > 0) {
        layout.blank.push_back({viewport.left + in_row * w, viewport.bottom + (rows - 1 - row) * h,
                                free, h});
      }
    }
  }
  return layout;
}

}  // namespace xstiff
