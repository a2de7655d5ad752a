// Why a frame shows nothing of the model, in words, so that a blank render names its cause
// instead of blaming the GL context: a model whose geoms all sit in groups the frames do not
// draw (MuJoCo's default view draws groups 0, 1 and 2; Menagerie keeps collision geoms in 3),
// geoms that are all transparent, or a camera that looks away from every geom. Only a scene
// with something in view that still comes out one flat colour is the GL context's fault.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace xstiff {

// Why the scene `scn` (as mjv_updateScene made it from m with `opt`) holds nothing of the
// model's bodies to draw: "no geom of the model's bodies is in a visible group: ..." or "...
// transparent ..."; "" when it holds a visible geom. The bodies' geoms are those not on the
// world body (a floor does not show the robot); the world's when the bodies have none.
std::string NothingToDraw(const mjModel* m, const mjvOption& opt, const mjvScene& scn);

// "" when some model geom of `scn` lies in the view of its camera, drawn into `viewport` of a
// frame `frame_height` pixels tall; else why not ("the camera sees nothing: ...").
std::string NothingInView(const mjvScene& scn, const mjrRect& viewport, int frame_height);

}  // namespace xstiff
