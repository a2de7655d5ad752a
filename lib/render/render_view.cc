#include "render/render_view.h"

#include <algorithm>
#include <stdexcept>

#include "common/errors.h"

namespace xstiff {
namespace {

// Room for MuJoCo's own decorations (sites, lights, frames) beyond the model's geoms.
constexpr int kSceneSlack = 500;

}  // namespace

RenderView::RenderView(const mjModel* m, const StateTrajectory& traj, const ViewOptions& options)
    : m_(m), traj_(traj), options_(options) {
  if (!m) throw InputError("RenderView: model is null");
  CheckTrajectory(m, traj_);
  if (options_.trace_segments < 1) options_.trace_segments = 1;
  if (!options_.trace_site.empty()) {
    trace_path_ = SitePath(m, traj_, SiteId(m, options_.trace_site.c_str()));
  }
  if (options_.phase_panels) joints_ = PhaseJoints(m, traj_, options_.phase_joints);

  mjv_defaultOption(&opt_);
  SetupCamera(m, options_.camera, cam_);
  mjv_defaultScene(&scn_);
  mjv_makeScene(m, &scn_, m->ngeom + m->nsite + kSceneSlack + options_.trace_segments);
  d_ = mj_makeData(m);
}

RenderView::~RenderView() {
  mjv_freeScene(&scn_);
  mj_deleteData(d_);
}

void RenderView::Pose(double t) {
  // last sample at or before t; binary search, trajectories can be long
  const auto& time = traj_.time;
  const auto it = std::upper_bound(time.begin(), time.end(), t + 1e-12);
  sample_ = it == time.begin() ? 0 : static_cast<size_t>(it - time.begin()) - 1;
  ApplySample(m_, d_, traj_, sample_);

  mjv_updateScene(m_, d_, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  scn_.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
  AddTrace();
}

void RenderView::AddTrace() {
  if (trace_path_.empty() || sample_ == 0) return;
  // evenly spaced sample indices 0 .. sample_, at most trace_segments segments, so a long
  // run costs a bounded number of geoms and the newest point is always the current one
  const size_t segments = std::min<size_t>(sample_, options_.trace_segments);
  size_t previous = 0;
  for (size_t s = 1; s <= segments; ++s) {
    if (scn_.ngeom >= scn_.maxgeom) break;
    const size_t k = s * sample_ / segments;
    const double* a = &trace_path_[3 * previous];
    const double* b = &trace_path_[3 * k];
    previous = k;
    if (mju_dist3(a, b) < 1e-9) continue;  // at rest: a zero-length capsule has no axis
    mjvGeom* g = scn_.geoms + scn_.ngeom;
    mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, options_.trace_rgba);
    mjv_makeConnector(g, mjGEOM_CAPSULE, options_.trace_radius, a[0], a[1], a[2], b[0], b[1],
                      b[2]);
    g->category = mjCAT_DECOR;
    g->emission = 0.3f;  // keep the trace readable where the light does not reach it
    ++scn_.ngeom;
  }
}

}  // namespace xstiff
