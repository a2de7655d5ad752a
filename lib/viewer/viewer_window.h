// The window of `xstiff view`: GLFW and MuJoCo's own renderer (mjv_/mjr_), all GL context code
// of the viewer in viewer_window.cc. It draws the session's run (the scene, the phase panels of
// the active joints, the status and help lines) and turns input into the session's actions:
//   left-drag   push: grab the body under the cursor, pull it toward the cursor (live_hand.h)
//   right-drag  turn the camera; scroll: zoom
//   space pause · s slow motion · r reset · v next variant (1 … 9: that one) · p panels ·
//   h hold the joint under the cursor (again: let go) · n one step (paused) · q / escape quit
// A script (input_script.h) drives the same handlers the GLFW callbacks call.
#pragma once

#include <string>
#include <vector>

#include "viewer/input_script.h"
#include "viewer/viewer_session.h"

namespace xstiff {

struct ViewerWindowOptions {
  int width = 960, height = 540;    // pixels
  std::vector<ScriptEvent> script;  // empty: a person at the keyboard
};

// Why no window can open here ("" if one can): no DISPLAY (nor WAYLAND_DISPLAY), or
// glfwInit failed (its own message).
std::string DisplayProblem();

// What a session measured: frames drawn and skipped, wall and simulated seconds, time spent drawing;
// physics_cost: wall seconds of stepping per simulated second over the session (NaN: none).
struct ViewerStats {
  long frames = 0, skipped_frames = 0, behind_frames = 0;
  double wall_seconds = 0, simulated_seconds = 0, draw_seconds = 0, physics_cost = 0;
  double real_time_factor() const { return wall_seconds > 0 ? simulated_seconds / wall_seconds : 0; }
};

// Opens the window and runs until it is closed, `q` or a script's quit; then session.Finish().
// Throws RunError if the window or its GL context cannot be made.
ViewerStats RunViewerWindow(ViewerSession& session, const ViewerWindowOptions& options);

}  // namespace xstiff
