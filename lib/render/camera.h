// Camera choice for a frame, and the projection of world points to pixels with the same
// maths mjr_render uses (so tests can find where a site is drawn).
#pragma once

#include <string>
#include <variant>

#include <mujoco/mujoco.h>

#include "render/state_trajectory.h"

namespace xstiff {

// A free camera that frames the robot over the whole motion (FitCameraToMotion); with no
// motion to fit, MuJoCo's default free camera (from the model's statistic center and extent).
struct DefaultCamera {};

// A free camera orbiting `lookat`.
struct FreeCamera {
  double lookat[3] = {0, 0, 0};  // m, world frame
  double distance = 2.0;         // m
  double azimuth = 90.0;         // deg about world z; 90 looks along +y, x to the right
  double elevation = -15.0;      // deg; negative looks down
};

// A camera defined in the model, <camera name="...">.
struct ModelCamera {
  std::string name;
};

using CameraSpec = std::variant<DefaultCamera, FreeCamera, ModelCamera>;

// Sets `cam` from `spec`; throws std::invalid_argument for an unknown model camera,
// listing the model's cameras.
void SetupCamera(const mjModel* m, const CameraSpec& spec, mjvCamera& cam);

// Points `cam` (a free camera) at the bounding sphere of the moving bodies' geoms over the
// samples of `traj` (at most 50, evenly spaced; the world body's floor and walls left out), from
// azimuth 90 (looking along +y: world x to the right) and elevation -15, at the distance where
// the sphere fills the vertical field of view. `d` is scratch. Leaves `cam` as it is for a
// model whose bodies have no geoms.
void FitCameraToMotion(const mjModel* m, mjData* d, const StateTrajectory& traj, mjvCamera& cam);

// A point in a frame: x to the right, y down from the top row, in pixels of the whole frame.
struct PixelPoint {
  double x = 0;
  double y = 0;
  bool visible = false;  // in front of the camera and inside the viewport
};

// Projects world point `pos` (m) through the scene's camera as updated by mjv_updateScene,
// for a scene drawn into `viewport` of a frame `frame_height` pixels tall. Mirrors
// mjr_render: the two eye cameras are averaged and the frustum's half-width follows the
// viewport's aspect ratio.
PixelPoint ProjectToPixel(const mjvScene& scn, const mjrRect& viewport, int frame_height,
                          const double pos[3]);

}  // namespace xstiff
