// What a scenario's `render:` section asks of the headless renderer (docs/rendering.md).
// Plain values only: the scenario knows nothing of GL; lib/render/ turns this into views.
// Still figures are written for every run whether or not the section is present; the
// section configures the video frames that `--render` writes.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.h"

namespace xstiff {

// A free camera orbiting `lookat`.
struct RenderFreeCamera {
  std::array<double, 3> lookat = {0, 0, 0};  // m, world frame
  double distance = 2.0;                     // m
  double azimuth = 90.0;                     // deg about world z; 90 looks along +y
  double elevation = -15.0;                  // deg; negative looks down
};

enum class RenderLayout { kSingle, kCompare };
inline constexpr EnumName<RenderLayout> kRenderLayoutNames[] = {{RenderLayout::kSingle, "single"},
                                                                {RenderLayout::kCompare, "compare"}};

struct RenderSpec {
  double fps = 30;            // frames per second of simulated time
  int width = 1280;           // pixels
  int height = 720;           // pixels
  // Camera: a model <camera> by name, else the free camera, else (neither given) MuJoCo's
  // default free camera for the model.
  std::string camera;
  std::optional<RenderFreeCamera> free_camera;
  std::string trace_site;     // site whose path is drawn; default: record.site
  bool shadows = true;
  bool phase_panels = true;   // q–q̇ panels in each frame
  // The joints that get a panel, in this order (hinge or slide joints of the model). Empty:
  // the scenario's joints (`joints:`, else the stiffness law's: 1, 2, 4 of a 1-2-4 Panda
  // experiment), else the first four hinge/slide joints. Written back only when given, so
  // the resolved scenario of a file without the key is unchanged.
  std::vector<std::string> panels;
  RenderLayout layout = RenderLayout::kSingle;
  // kCompare: the two variants drawn side by side into DIR/<scenario>/compare/frames/
  // (default: the file's first two variants).
  std::vector<std::string> compare;
};

}  // namespace xstiff
