// Still figures in the paper's style, drawn headless with mjr_figure on an offscreen buffer:
// the phase portrait per joint (Fig. 2-6, 8), the end-effector path in its principal plane
// (Fig. 3-6) and time series of several curves (Fig. 10, 12).
//
// Each figure overlays any number of variants (coupled vs uncoupled) as coloured curves
// with a legend. Returned as an Image; write it with WritePng(..., PngOptions::Figures()).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/render_context.h"
#include "render/state_trajectory.h"

namespace xstiff {

// One variant's motion in a figure.
struct NamedTrajectory {
  std::string name;        // legend entry, e.g. "coupled"
  const StateTrajectory* traj;  // not owned
};

// One curve of a time series.
struct Curve {
  std::string name;        // legend entry
  std::vector<double> t;   // s
  std::vector<double> y;   // in the plot's unit
};

// One plot of stacked time series.
struct TimeSeriesPlot {
  std::string quantity;    // e.g. "joint velocity qdot"
  std::string unit;        // e.g. "rad/s"
  std::vector<Curve> curves;
  bool fixed_range = false;  // use y_lo..y_hi instead of the data's range
  double y_lo = 0;
  double y_hi = 1;
};

// One line of a plot of a metric across a sweep axis.
struct XYLine {
  std::string name;        // legend entry, e.g. "c, T=0.5"
  std::vector<double> x, y;
};

class FigureRenderer {
 public:
  // Figures get 4x multisampling: they are kept, and smooth curves are worth the time.
  // They draw no 3D scene, so the context is made from an empty model and one renderer
  // serves every model (the batch keeps one per worker thread).
  explicit FigureRenderer(int width = 800, int height = 600);

  int Width() const { return context_.Settings().width; }
  int Height() const { return context_.Settings().height; }

  // One panel per joint (all hinge/slide joints if `joints` is empty), q against q̇ over the
  // whole trajectory, one curve per variant.
  Image PhasePortrait(const mjModel* m, const std::vector<NamedTrajectory>& variants,
                      const std::vector<std::string>& joints = {});

  // Path of site `site` of each variant in the principal plane of all their points, axes
  // in metres with equal spans so a straight line looks straight and a circle round.
  Image SitePathFigure(const mjModel* m, const std::vector<NamedTrajectory>& variants,
                       const std::string& site);

  // The plots stacked top to bottom, sharing the time axis range.
  Image TimeSeries(const std::vector<TimeSeriesPlot>& plots);

  // y against x, one line per entry (at most kPaletteSize), axes covering every point.
  Image LinePlot(const std::string& title, const std::string& xlabel, const std::vector<XYLine>& lines);

 private:
  Image Finish();

  RenderContext context_;
  std::unique_ptr<mjvFigure> figure_;
};

}  // namespace xstiff
