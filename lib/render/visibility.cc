#include "render/visibility.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "render/camera.h"

namespace xstiff {
namespace {

// The geoms that show the model: those of its bodies, else (no body has one) the world's.
bool Shows(const mjModel* m, int geom, bool bodies_have_geoms) {
  return !bodies_have_geoms || m->geom_bodyid[geom] != 0;
}

bool BodiesHaveGeoms(const mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) return true;
  }
  return false;
}

std::string List(const std::set<int>& values) {
  std::string out;
  for (int v : values) out += (out.empty() ? "" : ", ") + std::to_string(v);
  return out;
}

}  // namespace

std::string NothingToDraw(const mjModel* m, const mjvOption& opt, const mjvScene& scn) {
  if (m->ngeom == 0) return "the model has no geom to draw";
  const bool bodies = BodiesHaveGeoms(m);
  std::set<int> groups, drawn;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!Shows(m, g, bodies)) continue;
    const int group = std::clamp(m->geom_group[g], 0, mjNGROUP - 1);  // as mjv_updateScene reads it
    groups.insert(group);
    if (opt.geomgroup[group]) drawn.insert(group);
  }
  std::set<int> shown;
  for (int i = 0; i < mjNGROUP; ++i) {
    if (opt.geomgroup[i]) shown.insert(i);
  }
  if (drawn.empty()) {
    return "no geom of the model's bodies is in a visible group: they are in group " + List(groups) +
           ", and frames draw groups " + List(shown) +
           " (MuJoCo's default view, as its own viewer shows the model); put the display geoms in one of those "
           "groups (xstiff adapt --no-meshes does so for the models it writes)";
  }
  // MuJoCo leaves a geom of alpha 0 out of the scene or draws it invisible: either way no pixel
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < m->ngeom && Shows(m, g.objid, bodies) && g.rgba[3] > 0) {
      return "";
    }
  }
  return "every geom of the model's bodies in a visible group (group " + List(drawn) +
         ") is transparent (rgba alpha 0, of the geom or its material); give the display geoms an alpha above 0";
}

std::string NothingInView(const mjvScene& scn, const mjrRect& viewport, int frame_height) {
  int geoms = 0;
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    if (g.objtype != mjOBJ_GEOM) continue;
    ++geoms;
    const double pos[3] = {g.pos[0], g.pos[1], g.pos[2]};
    if (ProjectToPixel(scn, viewport, frame_height, pos).visible) return "";
  }
  if (geoms == 0) return "";  // nothing to see at all is NothingToDraw's to say
  const mjvGLCamera cam = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
  char where[160];
  std::snprintf(where, sizeof where, "at (%.3g, %.3g, %.3g) m looking along (%.2f, %.2f, %.2f)", cam.pos[0], cam.pos[1],
                cam.pos[2], cam.forward[0], cam.forward[1], cam.forward[2]);
  return std::string("the camera sees nothing: none of the model's ") + std::to_string(geoms) +
         " drawn geoms is in its view (camera " + where +
         "); choose another camera or free_camera in the scenario's render: section, or leave both out for the "
         "camera that frames the motion";
}

}  // namespace xstiff
