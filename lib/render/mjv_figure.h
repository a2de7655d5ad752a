// Filling MuJoCo's mjvFigure in the paper's plotting style: white pane, black text, fixed
// axis ranges rounded to readable ticks (plot/nice_ticks.h NiceAxis: the one tick rule the
// PLplot figures use too), curves decimated to what mjvFigure can hold.
#pragma once

#include <cstddef>
#include <memory>

#include <mujoco/mujoco.h>

#include "plot/nice_ticks.h"

namespace xstiff {

// Curve colours, chosen apart from each other and from the red current-point marker.
// The first two match the double pendulum's link colours.
constexpr int kPaletteSize = 8;
constexpr float kPalette[kPaletteSize][3] = {{0.85f, 0.45f, 0.10f}, {0.10f, 0.45f, 0.85f},
                                             {0.15f, 0.60f, 0.25f}, {0.55f, 0.25f, 0.70f},
                                             {0.45f, 0.45f, 0.45f}, {0.80f, 0.65f, 0.05f},
                                             {0.00f, 0.60f, 0.60f}, {0.90f, 0.45f, 0.65f}};
constexpr float kMarkerRgb[3] = {0.90f, 0.10f, 0.10f};

// mjvFigure is ~800 kB; keep it on the heap.
std::unique_ptr<mjvFigure> NewFigure();

// Paper style; `in_frame` uses thinner lines for the small panels of video frames.
void PaperStyle(mjvFigure& fig, bool in_frame);

// Fixed ranges and tick formats from two axes; labels may be null.
void SetAxes(mjvFigure& fig, const Axis& x, const Axis& y, const char* title,
             const char* xlabel);

// Line `line` through the Plottable points (x[k*x_stride], y[k*y_stride]) for k < n, evenly
// decimated to at most mjMAXLINEPNT points, first and last kept. `name` (may be null) goes to the legend.
void SetLine(mjvFigure& fig, int line, const double* x, size_t x_stride, const double* y,
             size_t y_stride, size_t n, const float rgb[3], const char* name);

// A plus-shaped marker at (x, y) drawn as line `line`, 4 % of the axis spans wide; none if
// (x, y) is not Plottable.
void SetMarker(mjvFigure& fig, int line, double x, double y, const Axis& xa, const Axis& ya,
               const float rgb[3]);

}  // namespace xstiff
