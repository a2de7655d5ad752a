#include "viewer/viewer_window.h"

#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "common/errors.h"
#include "render/image.h"
#include "render/mjv_figure.h"
#include "render/png_io.h"
#include "viewer/panel_axes.h"

namespace xstiff {
namespace {

std::string glfw_error;  // the last GLFW error, for messages
void KeepGlfwError(int, const char* description) { glfw_error = description ? description : "?"; }

constexpr const char* kHelpLine =
    "drag: push   right-drag: turn   scroll: zoom   space: pause   s: slow   r: reset   "
    "v, 1-9: variant   h: hold joint   p: panels   n: step   q: quit";
constexpr int kHelpHeight = 40;     // pixels kept free for the help line at the bottom
constexpr int kPanelPoints = 1000;  // points per phase panel (mjMAXLINEPNT)
constexpr int kPanelSpan = 4000;    // samples the panel looks back over: 4 s at 1 kHz

int KeyCode(const std::string& name) {
  if (name == "space") return GLFW_KEY_SPACE;
  if (name == "escape") return GLFW_KEY_ESCAPE;
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  return GLFW_KEY_UNKNOWN;
}

class Window {
 public:
  Window(ViewerSession& session, const ViewerWindowOptions& options) : session_(session), script_(options.script) {
    glfwSetErrorCallback(KeepGlfwError);
    if (!glfwInit()) throw RunError("cannot start GLFW: " + glfw_error);
    glfwWindowHint(GLFW_SAMPLES, 0);  // multisampling costs the software renderer more than it shows
    window_ = glfwCreateWindow(options.width, options.height, "xstiff view", nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw RunError("cannot open a window: " + glfw_error);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window_, this);
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
      Self(w).OnMouseButton(button, action);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { Self(w).OnCursorPos(x, y); });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { Self(w).OnScroll(dy); });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) { Self(w).OnKey(key, action); });
    mjv_defaultScene(&scn_);
    mjr_defaultContext(&con_);
    mjv_defaultOption(&opt_);
    mjv_defaultPerturb(&pert_);
    mjv_defaultCamera(&cam_);
    SyncModel();
    const Scenario& s = session_.variant();
    if (s.render && s.render->free_camera) {  // the scenario's view, as its frames have it
      const RenderFreeCamera& c = *s.render->free_camera;
      cam_.type = mjCAMERA_FREE;
      for (int i = 0; i < 3; ++i) cam_.lookat[i] = c.lookat[i];
      cam_.distance = c.distance;
      cam_.azimuth = c.azimuth;
      cam_.elevation = c.elevation;
    } else {
      mjv_defaultFreeCamera(model_, &cam_);
    }
  }

  ~Window() {
    mjv_freeScene(&scn_);
    mjr_freeContext(&con_);
    if (vis_) mj_deleteData(vis_);
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  // Runs until quit; returns what it measured.
  ViewerStats Run() {
    ViewerStats stats;
    const double begin = glfwGetTime();
    double last = begin;
    const double session_begin = session_.session_time();
    while (!quit_ && !glfwWindowShouldClose(window_)) {
      glfwPollEvents();
      const double now = glfwGetTime();
      session_.Advance(now - last, [this](double t) { DispatchScript(t); });
      last = now;
      DispatchScript(session_.session_time());  // events due while paused
      // physics that owes time steps on before the next frame (drawing is what a slow machine
      // can give up without losing simulated time), but a frame comes at least every
      // kMaxDrawGap; when stepping alone cannot keep up, skipping frames would not help
      const bool physics_bound = session_.pace().limit(session_.speed()) == PaceLimit::kPhysics;
      if (session_.owes() && !physics_bound && now - last_draw_ < kMaxDrawGap && !quit_) {
        session_.Skipped();
        ++stats.skipped_frames;
        continue;
      }
      const double draw = glfwGetTime();
      Draw();
      glfwSwapBuffers(window_);
      last_draw_ = glfwGetTime();
      session_.Drew(last_draw_ - draw);
      stats.draw_seconds += last_draw_ - draw;
      ++stats.frames;
      stats.behind_frames += session_.behind();
    }
    stats.physics_cost = session_.pace().physics_cost_total();
    stats.wall_seconds = glfwGetTime() - begin;
    stats.simulated_seconds = session_.session_time() - session_begin;
    return stats;
  }

  // The input handlers: the GLFW callbacks and the script call these.
  void OnMouseButton(int button, int action) {
    if (button == GLFW_MOUSE_BUTTON_RIGHT) right_ = action == GLFW_PRESS;
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    if (action == GLFW_RELEASE) {
      session_.hand().Release();
      pert_.active = 0;
      pert_.select = 0;
      return;
    }
    mjtNum point[3];
    const int body = BodyUnderCursor(point);
    if (body <= 0) return;
    mjtNum offset[3], local[3];
    mju_sub3(offset, point, vis_->xpos + 3 * body);
    mju_mulMatTVec(local, vis_->xmat + 9 * body, offset, 3, 3);  // Rᵀ(x − x_body): the body frame
    pert_.select = body;
    mju_copy3(pert_.localpos, local);
    mjv_initPerturb(model_, vis_, &scn_, &pert_);
    if (!session_.hand().Grab(model_, body, Eigen::Vector3d(local[0], local[1], local[2]),
                              Eigen::Vector3d(pert_.refpos[0], pert_.refpos[1], pert_.refpos[2]))) {
      pert_.select = 0;
      return;
    }
    pert_.active = mjPERT_TRANSLATE;
  }

  void OnCursorPos(double x, double y) {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    const double dx = (x - cx_) / height, dy = (y - cy_) / height;
    cx_ = x;
    cy_ = y;
    if (session_.hand().grabbed()) {
      UpdateScene();
      mjv_movePerturb(model_, vis_, mjMOUSE_MOVE_V, dx, dy, &scn_, &pert_);
      session_.hand().MoveTarget(Eigen::Vector3d(pert_.refpos[0], pert_.refpos[1], pert_.refpos[2]));
    } else if (right_) {
      mjv_moveCamera(model_, mjMOUSE_ROTATE_V, dx, dy, &scn_, &cam_);
    }
  }

  void OnScroll(double dy) { mjv_moveCamera(model_, mjMOUSE_ZOOM, 0, -0.05 * dy, &scn_, &cam_); }

  void OnKey(int key, int action) {
    if (action != GLFW_PRESS) return;
    const bool grabbed = session_.hand().grabbed();
    switch (key) {
      case GLFW_KEY_SPACE: session_.TogglePause(); break;
      case GLFW_KEY_S: session_.ToggleSlowMotion(); break;
      case GLFW_KEY_R: session_.Reset(); break;
      case GLFW_KEY_V: session_.NextVariant(); break;
      case GLFW_KEY_P: panels_ = !panels_; break;
      case GLFW_KEY_H: session_.ToggleHold(BodyUnderCursor(nullptr)); break;
      case GLFW_KEY_N:
        if (session_.paused()) session_.StepOnce();
        break;
      case GLFW_KEY_Q:
      case GLFW_KEY_ESCAPE: Quit(); break;
      default:
        if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 && static_cast<size_t>(key - GLFW_KEY_1) < session_.variants().size()) {
          session_.SwitchVariant(key - GLFW_KEY_1);
        }
    }
    // a new run (reset, switch) has a new hand: a drag in progress ends with the old one
    if (grabbed && !session_.hand().grabbed()) {
      pert_.active = 0;
      pert_.select = 0;
    }
  }

 private:
  static Window& Self(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

  // the body under the cursor at the state now (−1 for none) and the point hit on it (world)
  int BodyUnderCursor(mjtNum* point) {
    UpdateScene();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    mjtNum hit[3];
    int geom = -1, skin = -1;
    const int body = mjv_select(model_, vis_, &opt_, static_cast<mjtNum>(width) / height, cx_ / width,
                                (height - cy_) / height, &scn_, hit, &geom, &skin);
    if (point) mju_copy3(point, hit);
    return body;
  }

  void Quit() {
    quit_ = true;
    if (!session_.paused()) session_.TogglePause();  // no step after the quit
  }

  // every script event due at session time t, in order, through the handlers
  void DispatchScript(double t) {
    while (next_event_ < script_.size() && script_[next_event_].time <= t + 1e-9 && !quit_) {
      const ScriptEvent& e = script_[next_event_++];
      switch (e.action) {
        case ScriptAction::kPress: OnCursorPos(e.x, e.y); OnMouseButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS); break;
        case ScriptAction::kMove: OnCursorPos(e.x, e.y); break;
        case ScriptAction::kRelease: OnMouseButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE); break;
        case ScriptAction::kRightPress: OnCursorPos(e.x, e.y); OnMouseButton(GLFW_MOUSE_BUTTON_RIGHT, GLFW_PRESS); break;
        case ScriptAction::kRightRelease: OnMouseButton(GLFW_MOUSE_BUTTON_RIGHT, GLFW_RELEASE); break;
        case ScriptAction::kKey: OnKey(KeyCode(e.text), GLFW_PRESS); break;
        case ScriptAction::kScreenshot: Screenshot(e.text); break;
        case ScriptAction::kQuit: Quit(); break;
      }
    }
  }

  // scene and GL context for the run's model; remade when a reset or switch built a new one
  void SyncModel() {
    const mjModel* m = session_.loop().model();
    if (m == model_) return;
    const bool first = model_ == nullptr;
    if (!first) {
      mjv_freeScene(&scn_);
      mjr_freeContext(&con_);
      mj_deleteData(vis_);
    }
    model_ = m;
    vis_ = mj_makeData(model_);
    mjv_makeScene(model_, &scn_, 2000);
    mjr_makeContext(model_, &con_, mjFONTSCALE_100);  // the help line fits 960 pixels
    // the floor's reflection draws the scene a second time: the software renderer's largest cost
    scn_.flags[mjRND_REFLECTION] = 0;
  }

  // the run's state drawn from a copy (the run's data is never touched by drawing), with its
  // positions brought up to date (after mj_step2 they lag one step)
  void UpdateScene() {
    SyncModel();
    mj_copyData(vis_, model_, session_.loop().data());
    mj_kinematics(model_, vis_);
    mj_comPos(model_, vis_);
    mjv_updateScene(model_, vis_, &opt_, &pert_, &cam_, mjCAT_ALL, &scn_);
  }

  void Draw() {
    UpdateScene();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    const mjrRect viewport = {0, 0, width, height};
    mjr_render(viewport, &scn_, &con_);
    if (panels_) DrawPanels(viewport);
    DrawText(viewport);
  }

  // phase panels of the active joints: (q − q̂0, q̇) over the last kPanelSpan samples, each
  // joint in its own colour (named in its panel's legend), on the axes of panel_axes.h: the
  // same ±L on every panel, only widened when the run goes past them, never rescaled per frame
  void DrawPanels(const mjrRect& viewport) {
    const Recording& rec = session_.loop().recording();
    const std::vector<ScalarJoint>& active = session_.loop().active_joints();
    if (session_.runs() != axes_run_) {  // a new run (reset, switch): the axes start again
      axes_ = PanelAxes();
      axes_run_ = session_.runs();
    }
    if (active.empty() || rec.rows() == 0) return;
    const int n = static_cast<int>(std::min<size_t>(active.size(), 4));
    const int w = viewport.width / 5, h = std::min((viewport.height - kHelpHeight) / n, w);
    const size_t first = rec.rows() > kPanelSpan ? rec.rows() - kPanelSpan : 0;
    const size_t stride = std::max<size_t>(1, (rec.rows() - first + kPanelPoints - 1) / kPanelPoints);
    // the axes first, from every joint's points, so that all panels of a frame share them
    for (int j = 0; j < n; ++j) {
      const int qc = rec.Find("q:" + active[j].name), vc = rec.Find("qd:" + active[j].name);
      if (qc < 0 || vc < 0) continue;
      const double q0 = session_.loop().q_hat0()[j];
      for (size_t r = first; r < rec.rows(); r += stride) {
        const double x = rec.at(r, qc) - q0, y = rec.at(r, vc);
        if (Plottable(x) && Plottable(y)) axes_.Cover(std::abs(x), std::abs(y));
      }
    }
    const Axis x_axis = NiceAxis(-axes_.q, axes_.q, 3), y_axis = NiceAxis(-axes_.qd, axes_.qd, 3);
    for (int j = 0; j < n; ++j) {
      const int qc = rec.Find("q:" + active[j].name), vc = rec.Find("qd:" + active[j].name);
      if (qc < 0 || vc < 0) continue;
      mjvFigure& fig = *figure_;
      PaperStyle(fig, /*in_frame=*/true);
      fig.figurergba[3] = 0.8f;  // the scene shows through a little
      char title[128];
      // single spaces only: MuJoCo splits a title at two or more spaces into subplot titles
      std::snprintf(title, sizeof title, "%s: qdot [rad/s]", active[j].name.c_str());
      SetAxes(fig, x_axis, y_axis, title, "q - q0 [rad]");
      const float* rgb = kPalette[j % kPaletteSize];
      const double q0 = session_.loop().q_hat0()[j];
      int points = 0;
      for (size_t r = first; r < rec.rows() && points < kPanelPoints; r += stride) {
        const double x = rec.at(r, qc) - q0, y = rec.at(r, vc);
        if (!Plottable(x) || !Plottable(y)) continue;
        fig.linedata[0][2 * points] = static_cast<float>(x);
        fig.linedata[0][2 * points + 1] = static_cast<float>(y);
        ++points;
      }
      fig.linepnt[0] = points;
      for (int c = 0; c < 3; ++c) fig.linergb[0][c] = rgb[c];
      std::snprintf(fig.linename[0], sizeof fig.linename[0], "%s", active[j].name.c_str());
      fig.flg_legend = 1;
      const size_t last = rec.rows() - 1;
      SetMarker(fig, 1, rec.at(last, qc) - q0, rec.at(last, vc), x_axis, y_axis, kMarkerRgb);
      fig.linename[1][0] = 0;
      mjr_figure({viewport.width - w, viewport.height - (j + 1) * h, w, h}, &fig, &con_);
    }
  }

  void DrawText(const mjrRect& viewport) {
    char labels[256], values[512];
    std::snprintf(labels, sizeof labels, "variant\ntime\nreal time\nhand\nhold");
    char clock[240];
    if (session_.loop().ended()) {
      std::snprintf(clock, sizeof clock, "run ended: %.100s  (r: reset)", session_.loop().end_reason().c_str());
    } else if (session_.paused()) {
      std::snprintf(clock, sizeof clock, "PAUSED");
    } else {
      std::snprintf(clock, sizeof clock, "%s", PaceText(session_.pace(), session_.speed()).c_str());
    }
    const Eigen::Vector3d& f = session_.hand().last_force();
    const std::string held = session_.held_joint();
    std::snprintf(values, sizeof values, "%s (%zu/%zu)\n%.3f s\n%s\n%s\n%s", session_.variant().variant.c_str(),
                  session_.variant_index() + 1, session_.variants().size(), session_.loop().data()->time, clock,
                  session_.hand().grabbed() ? (std::to_string(static_cast<int>(std::round(f.norm()))) + " N").c_str() : "-",
                  held.empty() ? "-" : held.c_str());
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels, values, &con_);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, kHelpLine, nullptr, &con_);
  }

  // the window's pixels, drawn now, as a PNG (rows read bottom-up, flipped)
  void Screenshot(const std::string& path) {
    Draw();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    Image image(width, height);
    mjr_readPixels(image.rgb.data(), nullptr, {0, 0, width, height}, &con_);
    FlipRows(image);
    WritePng(path, image, PngOptions::Figures());
  }

  ViewerSession& session_;
  std::vector<ScriptEvent> script_;
  size_t next_event_ = 0;
  GLFWwindow* window_ = nullptr;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjvPerturb pert_;
  mjrContext con_;
  const mjModel* model_ = nullptr;
  mjData* vis_ = nullptr;
  bool panels_ = true, quit_ = false, right_ = false;
  double cx_ = 0, cy_ = 0;  // cursor, pixels from the top left
  double last_draw_ = 0;    // glfwGetTime() when the last frame was drawn
  std::unique_ptr<mjvFigure> figure_ = NewFigure();  // ~800 kB: one, reused by every panel
  PanelAxes axes_;          // the panels' axes for the run session_.runs() (panel_axes.h)
  long axes_run_ = -1;
};

}  // namespace

std::string DisplayProblem() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland)) return "no display (DISPLAY is not set)";
  glfwSetErrorCallback(KeepGlfwError);
  if (!glfwInit()) return "GLFW cannot start: " + glfw_error;
  // left initialised for the window (glfwInit again is a no-op; the window's end terminates
  // it): closing the probe's connection when it is the X server's only client makes the server
  // reset, and the window's connection could land in the reset ("Failed to open display")
  return "";
}

ViewerStats RunViewerWindow(ViewerSession& session, const ViewerWindowOptions& options) {
  ViewerStats stats;
  {
    Window window(session, options);
    stats = window.Run();
  }
  session.Finish();
  return stats;
}

}  // namespace xstiff
