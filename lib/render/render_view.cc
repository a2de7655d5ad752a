#include "render/render_view.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

#include "common/errors.h"
#include "render/mjv_figure.h"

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
    trace_path_ = PointPath(m, traj_, RequireSiteOrBody(m, options_.trace_site));  // a site or a body
  }
  if (options_.phase_panels) joints_ = PhaseJoints(m, traj_, options_.phase_joints);
  SetupForce();

  mjv_defaultOption(&opt_);
  SetupCamera(m, options_.camera, cam_);
  mjv_defaultScene(&scn_);
  mjv_makeScene(m, &scn_, m->ngeom + m->nsite + kSceneSlack + options_.trace_segments + 1);
  d_ = mj_makeData(m);
  if (std::holds_alternative<DefaultCamera>(options_.camera)) FitCameraToMotion(m, d_, traj_, cam_);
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
  AddForceArrow();
}

void RenderView::SetupForce() {
  if (options_.force.empty()) return;
  if (options_.force.size() != 3 * traj_.Size()) {
    throw InputError("RenderView: the force has " + std::to_string(options_.force.size() / 3) +
                     " rows for a trajectory of " + std::to_string(traj_.Size()) + " samples");
  }
  if (!options_.force_site.empty()) {
    force_site_ = SiteId(m_, options_.force_site.c_str());
  } else {
    force_body_ = mj_name2id(m_, mjOBJ_BODY, options_.force_body.c_str());
    if (force_body_ < 0) throw InputError("RenderView: no body '" + options_.force_body + "' for the force arrow");
  }
  double peak = 0;
  for (size_t k = 0; k < traj_.Size(); ++k) {
    const double n = mju_norm3(&options_.force[3 * k]);
    if (Plottable(n)) peak = std::max(peak, n);
  }
  if (!(peak > 1e-9)) return;  // never a force: no arrow, no legend
  force_ = options_.force;
  force_scale_ = options_.force_scale;
  if (force_scale_ <= 0) {
    // the largest 1-2-5 multiple of a power of ten at or below 0.3·extent / peak
    const double raw = 0.3 * m_->stat.extent / peak;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    force_scale_ = decade;
    for (double step : {2.0, 5.0}) {
      if (step * decade <= raw) force_scale_ = step * decade;
    }
  }
}

void RenderView::AddForceArrow() {
  if (force_.empty() || scn_.ngeom >= scn_.maxgeom) return;
  const double* f = &force_[3 * sample_];
  const double length = force_scale_ * mju_norm3(f);  // m
  if (!Plottable(length) || length < 1e-4) return;  // no force now (or under 0.1 mm of arrow)
  const double* p = force_site_ >= 0 ? d_->site_xpos + 3 * force_site_ : d_->xpos + 3 * force_body_;
  double tail[3];
  for (int i = 0; i < 3; ++i) tail[i] = p[i] - force_scale_ * f[i];
  // an arrow geom starts at its pos and runs along its local z, its head ending at size[2]/2
  // (MuJoCo's arrow mesh: shaft to size[2]/3, head to size[2]/2; measured, and what
  // mjv_makeConnector's arrows show: half the connector); so pos = tail, size[2] = 2·|s·f|,
  // z along f. Shaft width 1.5 % of the model's extent, so the arrow reads at any model size.
  const double width = 0.015 * m_->stat.extent;
  const double size[3] = {width, width, 2 * length};
  double quat[4], mat[9], dir[3] = {f[0], f[1], f[2]};
  mju_normalize3(dir);
  mju_quatZ2Vec(quat, dir);
  mju_quat2Mat(mat, quat);
  mjvGeom* g = scn_.geoms + scn_.ngeom;
  mjv_initGeom(g, mjGEOM_ARROW, size, tail, mat, options_.force_rgba);
  g->category = mjCAT_DECOR;
  g->emission = 0.4f;
  ++scn_.ngeom;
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
