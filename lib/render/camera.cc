#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/errors.h"

namespace xstiff {

void SetupCamera(const mjModel* m, const CameraSpec& spec, mjvCamera& cam) {
  mjv_defaultCamera(&cam);
  if (std::holds_alternative<DefaultCamera>(spec)) {
    mjv_defaultFreeCamera(m, &cam);
  } else if (const auto* free_cam = std::get_if<FreeCamera>(&spec)) {
    cam.type = mjCAMERA_FREE;
    mju_copy3(cam.lookat, free_cam->lookat);
    cam.distance = free_cam->distance;
    cam.azimuth = free_cam->azimuth;
    cam.elevation = free_cam->elevation;
  } else {
    const std::string& name = std::get<ModelCamera>(spec).name;
    const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
    if (id < 0) {
      std::string names;
      for (int i = 0; i < m->ncam; ++i) {
        const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
        names += std::string(names.empty() ? "" : ", ") + (n ? n : "(unnamed)");
      }
      throw InputError("camera '" + name + "' not found in the model; cameras: " +
                                  (names.empty() ? "none (use a free camera)" : names));
    }
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = id;
  }
}

void FitCameraToMotion(const mjModel* m, mjData* d, const StateTrajectory& traj, mjvCamera& cam) {
  double lo[3] = {mjMAXVAL, mjMAXVAL, mjMAXVAL}, hi[3] = {-mjMAXVAL, -mjMAXVAL, -mjMAXVAL};
  bool any = false;
  const size_t n = traj.Size(), samples = std::min<size_t>(n, 50);
  for (size_t s = 0; s < samples; ++s) {
    ApplySample(m, d, traj, samples == 1 ? 0 : s * (n - 1) / (samples - 1));
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == 0) continue;  // the world's own geoms: floor, walls
      const double r = m->geom_rbound[g];
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], d->geom_xpos[3 * g + i] - r);
        hi[i] = std::max(hi[i], d->geom_xpos[3 * g + i] + r);
      }
      any = true;
    }
  }
  if (!any) return;
  double radius = 0;
  for (int i = 0; i < 3; ++i) {
    cam.lookat[i] = 0.5 * (lo[i] + hi[i]);
    radius += 0.25 * (hi[i] - lo[i]) * (hi[i] - lo[i]);
  }
  radius = std::sqrt(radius);
  cam.type = mjCAMERA_FREE;
  cam.azimuth = 90;
  cam.elevation = -15;
  // the sphere touches the top and bottom of the view: sin(fovy/2) = radius / distance
  cam.distance = radius / std::sin(0.5 * m->vis.global.fovy * mjPI / 180);
}

PixelPoint ProjectToPixel(const mjvScene& scn, const mjrRect& viewport, int frame_height,
                          const double pos[3]) {
  const mjvGLCamera cam = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
  double forward[3], up[3], right[3], rel[3];
  for (int i = 0; i < 3; ++i) {
    forward[i] = cam.forward[i];
    up[i] = cam.up[i];
    rel[i] = pos[i] - cam.pos[i];
  }
  mju_cross(right, forward, up);

  // camera-frame coordinates, then the glFrustum mapping onto the near plane
  const double depth = mju_dot3(rel, forward);
  PixelPoint pixel;
  if (depth <= cam.frustum_near) return pixel;
  const double half_height = 0.5 * (cam.frustum_top - cam.frustum_bottom);
  const double half_width = half_height * viewport.width / viewport.height;
  const double center_y = 0.5 * (cam.frustum_top + cam.frustum_bottom);
  const double near_x = cam.frustum_near * mju_dot3(rel, right) / depth;
  const double near_y = cam.frustum_near * mju_dot3(rel, up) / depth;
  const double ndc_x = (near_x - cam.frustum_center) / half_width;   // -1..1
  const double ndc_y = (near_y - center_y) / half_height;            // -1..1

  // GL window coordinates count rows from the bottom; frames count them from the top
  const double gl_x = viewport.left + 0.5 * (ndc_x + 1) * viewport.width;
  const double gl_y = viewport.bottom + 0.5 * (ndc_y + 1) * viewport.height;
  pixel.x = gl_x;
  pixel.y = frame_height - gl_y;
  pixel.visible = ndc_x > -1 && ndc_x < 1 && ndc_y > -1 && ndc_y < 1;
  return pixel;
}

}  // namespace xstiff
