#include "render/phase_panels.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "common/errors.h"

namespace xstiff {
namespace {

// Smallest and largest Plottable value of v[0], v[stride], ... (n values); 0, 0 if none.
void Range(const double* v, size_t n, size_t stride, double& lo, double& hi) {
  bool seen = false;
  lo = hi = 0;
  for (size_t k = 0; k < n; ++k) {
    const double x = v[k * stride];
    if (!Plottable(x)) continue;
    lo = seen ? std::min(lo, x) : x;
    hi = seen ? std::max(hi, x) : x;
    seen = true;
  }
}

PhaseJoint MakeJoint(const mjModel* m, const StateTrajectory& traj, int id) {
  PhaseJoint j;
  const char* name = mj_id2name(m, mjOBJ_JOINT, id);
  j.name = name ? name : "joint " + std::to_string(id);
  j.qposadr = m->jnt_qposadr[id];
  j.dofadr = m->jnt_dofadr[id];
  j.angular = m->jnt_type[id] == mjJNT_HINGE;
  j.q_axis = AxisOf(traj.qpos.data() + j.qposadr, traj.Size(), traj.nq, 5);
  j.qdot_axis = AxisOf(traj.qvel.data() + j.dofadr, traj.Size(), traj.nv, 5);
  Range(traj.qpos.data() + j.qposadr, traj.Size(), traj.nq, j.q_min, j.q_max);
  Range(traj.qvel.data() + j.dofadr, traj.Size(), traj.nv, j.qdot_min, j.qdot_max);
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
  // at most three panels per column (row); a column (row) with fewer panels gives each more
  // room, so the block is tiled without gaps
  const int lines = (n_panels + 2) / 3;
  auto in_line = [&](int line) { return n_panels / lines + (line < n_panels % lines ? 1 : 0); };
  const int most = in_line(0);
  if (vw >= 1.2 * vh) {
    // columns on the right, the full height; panels 1.3:1 (wide enough for tick labels), the
    // block at most 42 % of the width
    const int w = std::min(static_cast<int>(1.3 * vh / most), static_cast<int>(0.42 * vw / lines));
    layout.scene.width = vw - lines * w;
    for (int col = 0; col < lines; ++col) {
      const int count = in_line(col);
      for (int row = 0; row < count; ++row) {
        const int top = row * vh / count, bottom = (row + 1) * vh / count;  // from the top
        layout.panels.push_back({viewport.left + layout.scene.width + col * w, viewport.bottom + vh - bottom, w,
                                 bottom - top});
      }
    }
  } else {
    // rows at the bottom, the full width (a half of the compare layout), at most 42 % of the height
    const int h = std::min(static_cast<int>(0.8 * vw / most), static_cast<int>(0.42 * vh / lines));
    layout.scene.bottom = viewport.bottom + lines * h;
    layout.scene.height = vh - lines * h;
    for (int row = 0; row < lines; ++row) {
      const int count = in_line(row);
      for (int col = 0; col < count; ++col) {
        const int left = col * vw / count, right = (col + 1) * vw / count;
        layout.panels.push_back({viewport.left + left, viewport.bottom + (lines - 1 - row) * h, right - left, h});
      }
    }
  }
  return layout;
}

}  // namespace xstiff
