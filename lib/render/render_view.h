// One variant as it is drawn: a model, its trajectory, what to show, and the MuJoCo
// scene state (mjData, mjvScene, camera) posed at a chosen time.
//
// Everything that depends on the whole trajectory (the end-effector path, phase-plot axes)
// is computed once here, so drawing a frame costs only the frame.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/camera.h"
#include "render/phase_panels.h"
#include "render/state_trajectory.h"

namespace xstiff {

struct ViewOptions {
  CameraSpec camera = DefaultCamera{};
  std::string label;        // drawn under the time label, e.g. "coupled"
  bool time_label = true;
  // Shadows make frames ~4x slower on llvmpipe (docs/rendering.md) but show depth.
  bool shadows = true;

  std::string trace_site;   // site whose path is drawn, e.g. "ee"; empty: no trace
  int trace_segments = 300; // upper bound on trace geoms; older samples are decimated
  double trace_radius = 0.003;  // m
  float trace_rgba[4] = {0.15f, 0.60f, 0.25f, 1.0f};

  bool phase_panels = true;
  std::vector<std::string> phase_joints;  // empty: the first four hinge/slide joints

  // The interaction force (a push, a guiding hand) as an arrow ending at the point it acts on,
  // from the tail at p - s·f to p: (T x 3) N, world frame, one row per trajectory sample;
  // empty: no arrow. The point is `force_site`'s position, else `force_body`'s origin.
  std::vector<double> force;
  std::string force_site;
  std::string force_body;
  // s, m per N; 0: the 1-2-5 value that makes the largest force 30 % of the model's extent
  double force_scale = 0;
  float force_rgba[4] = {0.85f, 0.15f, 0.75f, 1.0f};  // magenta: apart from links, trace, floor
};

class RenderView {
 public:
  // Copies the trajectory; m must outlive the view. Throws std::invalid_argument for a
  // trajectory that does not fit m or an unknown site, camera or joint.
  RenderView(const mjModel* m, const StateTrajectory& traj, const ViewOptions& options);
  ~RenderView();
  RenderView(const RenderView&) = delete;
  RenderView& operator=(const RenderView&) = delete;

  // Poses the model at the last sample at or before t (clamped to the trajectory) and
  // rebuilds the scene: model geoms plus the trace up to that sample.
  void Pose(double t);

  const mjModel* Model() const { return m_; }
  const mjData* Data() const { return d_; }
  const StateTrajectory& Traj() const { return traj_; }
  const ViewOptions& Options() const { return options_; }
  const std::vector<PhaseJoint>& Joints() const { return joints_; }
  size_t Sample() const { return sample_; }
  // The force arrow's scale (m per N; 0 without an arrow) and the force at the current sample (N).
  double ForceScale() const { return force_.empty() ? 0 : force_scale_; }
  const double* Force() const { return force_.empty() ? nullptr : &force_[3 * sample_]; }
  double StartTime() const { return traj_.time.front(); }
  double EndTime() const { return traj_.time.back(); }
  // what the scene draws: MuJoCo's default options (geom groups 0, 1, 2; render/visibility.h)
  const mjvOption& Opt() const { return opt_; }
  mjvScene& Scene() { return scn_; }
  const mjvScene& Scene() const { return scn_; }

 private:
  void SetupForce();
  void AddTrace();
  void AddForceArrow();

  const mjModel* m_;
  mjData* d_ = nullptr;
  StateTrajectory traj_;
  ViewOptions options_;
  std::vector<PhaseJoint> joints_;
  std::vector<double> trace_path_;  // (T x 3) site positions, m; empty without a trace
  std::vector<double> force_;       // (T x 3) N; empty without a force arrow
  int force_site_ = -1, force_body_ = -1;
  double force_scale_ = 0;          // m per N
  size_t sample_ = 0;
  mjvOption opt_;
  mjvCamera cam_;
  mjvScene scn_;
};

}  // namespace xstiff
