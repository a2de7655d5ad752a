#include "render/state_trajectory.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/cancellation.h"
#include "common/errors.h"

namespace xstiff {

void CheckTrajectory(const mjModel* m, const StateTrajectory& traj) {
  if (traj.nq != m->nq || traj.nv != m->nv) {
    throw InputError("trajectory has nq=" + std::to_string(traj.nq) +
                                ", nv=" + std::to_string(traj.nv) + " but the model has nq=" +
                                std::to_string(m->nq) + ", nv=" + std::to_string(m->nv));
  }
  const size_t n = traj.Size();
  if (n == 0) throw InputError("trajectory is empty: nothing to render");
  if (traj.qpos.size() != n * traj.nq || traj.qvel.size() != n * traj.nv) {
    throw InputError("trajectory qpos/qvel sizes do not match its time samples");
  }
  for (size_t k = 1; k < n; ++k) {
    if (!(traj.time[k] >= traj.time[k - 1])) {
      throw InputError("trajectory time goes backwards at sample " +
                                  std::to_string(k));
    }
  }
}

void ApplySample(const mjModel* m, mjData* d, const StateTrajectory& traj, size_t k) {
  d->time = traj.time[k];
  mju_copy(d->qpos, traj.Qpos(k), m->nq);
  mju_copy(d->qvel, traj.Qvel(k), m->nv);
  mj_fwdPosition(m, d);
}

std::vector<size_t> FrameSamples(const StateTrajectory& traj, double fps) {
  if (!(fps > 0)) throw InputError("frame rate must be positive (frames per second)");
  std::vector<size_t> samples;
  const double t0 = traj.time.front();
  const double duration = traj.time.back() - t0;
  // a small tolerance so that a frame falling exactly on a sample time is not lost to rounding
  const long frames = static_cast<long>(std::floor(duration * fps + 1e-9)) + 1;
  size_t k = 0;
  for (long f = 0; f < frames; ++f) {
    const double t = t0 + f / fps + 1e-12;
    while (k + 1 < traj.Size() && traj.time[k + 1] <= t) ++k;
    samples.push_back(k);
  }
  return samples;
}

std::vector<double> SitePath(const mjModel* m, const StateTrajectory& traj, int site_id) {
  return PointPath(m, traj, RecordPoint{mjOBJ_SITE, site_id});
}

std::vector<double> PointPath(const mjModel* m, const StateTrajectory& traj, RecordPoint point) {
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  std::vector<double> path(3 * traj.Size());
  for (size_t k = 0; k < traj.Size(); ++k) {
    if (k % 1024 == 0) ThrowIfInterrupted(" while drawing figures");  // a long recording: ~1 ms per 1024
    d->time = traj.time[k];
    mju_copy(d->qpos, traj.Qpos(k), m->nq);
    mj_kinematics(m, d.get());  // site and body positions need nothing beyond kinematics
    mju_copy3(&path[3 * k], RecordPointPosition(d.get(), point));
  }
  return path;
}

int SiteId(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SITE, name);
  if (id >= 0) return id;
  std::string names;
  for (int i = 0; i < m->nsite; ++i) {
    const char* n = mj_id2name(m, mjOBJ_SITE, i);
    names += std::string(names.empty() ? "" : ", ") + (n ? n : "(unnamed)");
  }
  throw InputError(std::string("site '") + name + "' not found in the model; sites: " +
                              (names.empty() ? "none" : names));
}

}  // namespace xstiff
