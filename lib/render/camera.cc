#include "render/camera.h"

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
