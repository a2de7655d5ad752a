// The renderer's input: a recorded sequence of states of one model.
//
// The renderer knows nothing about scenarios or how the motion was produced; a recording
// from the simulator, an optimised trajectory or a test's hand-made states all fit here.
#pragma once

#include <cstddef>
#include <vector>

#include <mujoco/mujoco.h>

#include "model/model.h"

namespace xstiff {

struct StateTrajectory {
  int nq = 0;                 // must equal the model's nq
  int nv = 0;                 // must equal the model's nv
  std::vector<double> time;   // s, non-decreasing (T)
  std::vector<double> qpos;   // (T x nq), row-major
  std::vector<double> qvel;   // rad/s or m/s (T x nv), row-major

  size_t Size() const { return time.size(); }
  const double* Qpos(size_t k) const { return &qpos[k * nq]; }
  const double* Qvel(size_t k) const { return &qvel[k * nv]; }
  void Append(double t, const double* q, const double* qdot) {
    time.push_back(t);
    qpos.insert(qpos.end(), q, q + nq);
    qvel.insert(qvel.end(), qdot, qdot + nv);
  }
};

// Throws std::invalid_argument if traj does not fit m (sizes, empty, time going backwards).
void CheckTrajectory(const mjModel* m, const StateTrajectory& traj);

// Writes sample k into d and computes what drawing needs. mj_fwdPosition, not mj_forward:
// positions suffice for the scene, and it does not run mjcb_passive, which belongs to the
// simulation (and may be a process-wide stiffness callback).
void ApplySample(const mjModel* m, mjData* d, const StateTrajectory& traj, size_t k);

// Index of the sample shown at each frame, frames every 1/fps seconds of simulated time from
// the first sample: the last sample at or before the frame time.
std::vector<size_t> FrameSamples(const StateTrajectory& traj, double fps);

// World position of site `site_id` at every sample: (T x 3), m.
std::vector<double> SitePath(const mjModel* m, const StateTrajectory& traj, int site_id);

// The same for record.site's point: a site, or a body's frame origin (model.h RequireSiteOrBody).
std::vector<double> PointPath(const mjModel* m, const StateTrajectory& traj, RecordPoint point);

// Site id by name; throws with the list of available sites if not found.
int SiteId(const mjModel* m, const char* name);

}  // namespace xstiff
