#include "render/still_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/errors.h"
#include "model/model.h"
#include "render/phase_panels.h"
#include "render/mjv_figure.h"
#include "render/principal_plane.h"

namespace xstiff {
namespace {

RenderSettings FigureSettings(int width, int height) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.samples = 4;
  settings.shadow_size = 64;  // figures draw no 3D scene
  settings.font_scale = mjFONTSCALE_100;  // 800x600 panels: the 150 % font crowds the axes
  return settings;
}

// Grid of n equal cells filling `full`, row-major from the top, at most `max_cols` wide.
std::vector<mjrRect> Grid(const mjrRect& full, int n, int max_cols) {
  const int cols = std::max(1, std::min(n, max_cols));
  const int rows = (n + cols - 1) / cols;
  std::vector<mjrRect> cells;
  for (int i = 0; i < n; ++i) {
    const int row = i / cols, col = i % cols;
    const int w = full.width / cols, h = full.height / rows;
    cells.push_back({full.left + col * w, full.bottom + full.height - (row + 1) * h, w, h});
  }
  return cells;
}

void CheckVariants(const std::vector<NamedTrajectory>& variants) {
  if (variants.empty()) throw InputError("a figure needs at least one trajectory");
  if (static_cast<int>(variants.size()) > kPaletteSize) {
    throw InputError("a figure holds at most " + std::to_string(kPaletteSize) +
                     " variants (one colour each)");
  }
  for (const auto& v : variants) {
    if (!v.traj) throw InputError("figure variant '" + v.name + "' has no trajectory");
  }
}

// Two axes with the same 1-2-5 step and the same number of ticks, covering [u_lo, u_hi] and
// [v_lo, v_hi]: equal spans, so a straight path looks straight and a circle round.
void EqualAxes(double u_lo, double u_hi, double v_lo, double v_hi, Axis* u, Axis* v) {
  if (!Plottable(u_lo) || !Plottable(u_hi) || !Plottable(v_lo) || !Plottable(v_hi)) {
    u_lo = v_lo = -1;  // no drawable point: an empty pane, not a loop that never ends
    u_hi = v_hi = 1;
  }
  const Axis span = NiceAxis(0, std::max(u_hi - u_lo, v_hi - v_lo), 8);
  const double step = (span.hi - span.lo) / (span.ticks - 1);
  // fewest common steps such that both ranges, centred on their data, are covered; the span
  // holds both ranges in at most 7 steps, so rounding the centres needs at most 2 more
  for (int steps = 1; steps <= span.ticks + 2; ++steps) {
    const double u0 = step * std::round((0.5 * (u_lo + u_hi) - 0.5 * steps * step) / step);
    const double v0 = step * std::round((0.5 * (v_lo + v_hi) - 0.5 * steps * step) / step);
    const double eps = 1e-9 * step;
    if (u0 <= u_lo + eps && u0 + steps * step >= u_hi - eps && v0 <= v_lo + eps &&
        v0 + steps * step >= v_hi - eps) {
      *u = span;
      *v = span;
      u->lo = u0;
      u->hi = u0 + steps * step;
      v->lo = v0;
      v->hi = v0 + steps * step;
      u->ticks = v->ticks = steps + 1;
      return;
    }
  }
  // not reached for finite input; equal spans from each range's own low end
  *u = span;
  *v = span;
  u->lo = u_lo;
  u->hi = u_lo + (span.hi - span.lo);
  v->lo = v_lo;
  v->hi = v_lo + (span.hi - span.lo);
}

// The Plottable points (rows of 3) of a site path: a diverged run's last rows may be NaN.
std::vector<double> PlottablePoints(const std::vector<double>& path) {
  std::vector<double> kept;
  kept.reserve(path.size());
  for (size_t k = 0; k + 2 < path.size(); k += 3) {
    if (Plottable(path[k]) && Plottable(path[k + 1]) && Plottable(path[k + 2])) {
      kept.insert(kept.end(), path.begin() + k, path.begin() + k + 3);
    }
  }
  return kept;
}

Axis Union(const Axis& a, const Axis& b) {
  return NiceAxis(std::min(a.lo, b.lo), std::max(a.hi, b.hi), 5);
}

}  // namespace

FigureRenderer::FigureRenderer(int width, int height)
    : context_(LoadModelFromString("<mujoco/>").get(), FigureSettings(width, height)),
      figure_(NewFigure()) {}

Image FigureRenderer::Finish() {
  Image image;
  context_.ReadFrame(image);
  return image;
}

Image FigureRenderer::PhasePortrait(const mjModel* m, const std::vector<NamedTrajectory>& variants,
                                    const std::vector<std::string>& joints) {
  CheckVariants(variants);
  // joints and per-variant axes; the panel axis is their union so variants compare directly
  std::vector<std::vector<PhaseJoint>> per_variant;
  for (const auto& v : variants) {
    CheckTrajectory(m, *v.traj);
    per_variant.push_back(PhaseJoints(m, *v.traj, joints, m->njnt));
  }
  const size_t n = per_variant[0].size();
  if (n == 0) throw InputError("the model has no hinge or slide joint to plot");

  context_.Bind();
  mjr_rectangle(context_.FullViewport(), 1, 1, 1, 1);
  const std::vector<mjrRect> cells = Grid(context_.FullViewport(), static_cast<int>(n), 3);
  for (size_t j = 0; j < n; ++j) {
    PhaseJoint joint = per_variant[0][j];
    for (const auto& pv : per_variant) {
      joint.q_axis = Union(joint.q_axis, pv[j].q_axis);
      joint.qdot_axis = Union(joint.qdot_axis, pv[j].qdot_axis);
    }
    mjvFigure& fig = *figure_;
    FillPhaseFigure(joint, *variants[0].traj, variants[0].traj->Size() - 1, kPalette[0], false,
                    fig);
    fig.linepnt[1] = 0;  // no current-point marker in a still figure
    for (size_t v = 0; v < variants.size(); ++v) {
      const StateTrajectory& traj = *variants[v].traj;
      SetLine(fig, static_cast<int>(v), traj.qpos.data() + joint.qposadr, traj.nq,
              traj.qvel.data() + joint.dofadr, traj.nv, traj.Size(), kPalette[v],
              variants[v].name.c_str());
    }
    fig.flg_legend = variants.size() > 1;
    mjr_figure(cells[j], &fig, context_.Con());
  }
  return Finish();
}

Image FigureRenderer::SitePathFigure(const mjModel* m, const std::vector<NamedTrajectory>& variants,
                                     const std::string& site) {
  CheckVariants(variants);
  const RecordPoint point = RequireSiteOrBody(m, site);  // record.site: a site or a body
  std::vector<std::vector<double>> paths;
  std::vector<double> all;
  for (const auto& v : variants) {
    CheckTrajectory(m, *v.traj);
    paths.push_back(PlottablePoints(PointPath(m, *v.traj, point)));
    all.insert(all.end(), paths.back().begin(), paths.back().end());
  }
  // one plane for all variants, so their pictures share axes
  const PrincipalPlane plane = FitPrincipalPlane(all.data(), all.size() / 3);
  const std::vector<double> uv_all = ProjectToPlane(plane, all.data(), all.size() / 3);
  // no point at all (every row diverged): NaN ends, which EqualAxes turns into an empty pane
  const double none = uv_all.empty() ? std::nan("") : 0.0;
  double u_lo = none, u_hi = none, v_lo = none, v_hi = none;
  for (size_t k = 0; k < uv_all.size() / 2; ++k) {
    u_lo = k ? std::min(u_lo, uv_all[2 * k]) : uv_all[2 * k];
    u_hi = k ? std::max(u_hi, uv_all[2 * k]) : uv_all[2 * k];
    v_lo = k ? std::min(v_lo, uv_all[2 * k + 1]) : uv_all[2 * k + 1];
    v_hi = k ? std::max(v_hi, uv_all[2 * k + 1]) : uv_all[2 * k + 1];
  }
  Axis u_axis, v_axis;
  EqualAxes(u_lo, u_hi, v_lo, v_hi, &u_axis, &v_axis);

  mjvFigure& fig = *figure_;
  PaperStyle(fig, false);
  // directions to two decimals, without a "-0.00" for a component that is zero
  auto c = [&](int axis, int i) {
    const double x = plane.axis[axis][i];
    return std::fabs(x) < 0.005 ? 0.0 : x;
  };
  char title[200], xlabel[100];
  std::snprintf(title, sizeof(title), "%s path: v [m] along (%.2f, %.2f, %.2f)", site.c_str(),
                c(1, 0), c(1, 1), c(1, 2));
  std::snprintf(xlabel, sizeof(xlabel), "u [m] along (%.2f, %.2f, %.2f)", c(0, 0), c(0, 1),
                c(0, 2));
  SetAxes(fig, u_axis, v_axis, title, xlabel);
  for (size_t v = 0; v < variants.size(); ++v) {
    const size_t n = paths[v].size() / 3;
    const std::vector<double> uv = ProjectToPlane(plane, paths[v].data(), n);
    // each variant's own straightness: second over first principal variance
    const PrincipalPlane own = FitPrincipalPlane(paths[v].data(), n);
    char name[100];
    std::snprintf(name, sizeof(name), "%s (var2/var1 %.2g)", variants[v].name.c_str(),
                  own.variance[0] > 0 ? own.variance[1] / own.variance[0] : 0.0);
    SetLine(fig, static_cast<int>(v), uv.data(), 2, uv.data() + 1, 2, n, kPalette[v], name);
  }
  fig.flg_legend = 1;

  context_.Bind();
  const mjrRect full = context_.FullViewport();
  mjr_rectangle(full, 1, 1, 1, 1);
  // a square cell keeps the equal spans roughly equal on screen
  const int side = std::min(full.width, full.height);
  mjr_figure({(full.width - side) / 2, (full.height - side) / 2, side, side}, &fig,
             context_.Con());
  return Finish();
}

Image FigureRenderer::TimeSeries(const std::vector<TimeSeriesPlot>& plots) {
  if (plots.empty()) throw InputError("a time-series figure needs at least one plot");
  double t_lo = 0, t_hi = 0;
  bool first = true;
  for (const auto& plot : plots) {
    if (plot.curves.empty() || static_cast<int>(plot.curves.size()) > kPaletteSize) {
      throw InputError("plot '" + plot.quantity + "' needs 1 to " +
                       std::to_string(kPaletteSize) + " curves");
    }
    for (const auto& c : plot.curves) {
      if (c.t.size() != c.y.size() || c.t.empty()) {
        throw InputError("curve '" + c.name + "' has mismatched or empty t and y");
      }
      t_lo = first ? c.t.front() : std::min(t_lo, c.t.front());
      t_hi = first ? c.t.back() : std::max(t_hi, c.t.back());
      first = false;
    }
  }
  const Axis t_axis = NiceAxis(t_lo, t_hi, 7);

  context_.Bind();
  mjr_rectangle(context_.FullViewport(), 1, 1, 1, 1);
  const std::vector<mjrRect> cells = Grid(context_.FullViewport(), static_cast<int>(plots.size()), 1);
  for (size_t p = 0; p < plots.size(); ++p) {
    const TimeSeriesPlot& plot = plots[p];
    Axis y_axis = NiceAxis(plot.y_lo, plot.y_hi, 5);
    if (!plot.fixed_range) {
      y_axis = AxisOf(plot.curves[0].y.data(), plot.curves[0].y.size(), 1, 5);
      for (const auto& c : plot.curves) y_axis = Union(y_axis, AxisOf(c.y.data(), c.y.size(), 1, 5));
    }
    mjvFigure& fig = *figure_;
    PaperStyle(fig, false);
    const std::string title = plot.quantity + " [" + plot.unit + "]";
    SetAxes(fig, t_axis, y_axis, title.c_str(), "t [s]");
    for (size_t c = 0; c < plot.curves.size(); ++c) {
      const Curve& curve = plot.curves[c];
      SetLine(fig, static_cast<int>(c), curve.t.data(), 1, curve.y.data(), 1, curve.t.size(),
              kPalette[c], curve.name.c_str());
    }
    fig.flg_legend = 1;
    mjr_figure(cells[p], &fig, context_.Con());
  }
  return Finish();
}

Image FigureRenderer::LinePlot(const std::string& title, const std::string& xlabel,
                               const std::vector<XYLine>& lines) {
  if (lines.empty() || static_cast<int>(lines.size()) > kPaletteSize) {
    throw InputError("plot '" + title + "' needs 1 to " + std::to_string(kPaletteSize) + " lines");
  }
  std::vector<double> xs, ys;
  for (const XYLine& line : lines) {
    if (line.x.size() != line.y.size() || line.x.empty()) {
      throw InputError("line '" + line.name + "' has mismatched or empty x and y");
    }
    xs.insert(xs.end(), line.x.begin(), line.x.end());
    ys.insert(ys.end(), line.y.begin(), line.y.end());
  }
  const Axis x_axis = AxisOf(xs.data(), xs.size(), 1, 7);
  const Axis y_axis = AxisOf(ys.data(), ys.size(), 1, 6);

  mjvFigure& fig = *figure_;
  PaperStyle(fig, false);
  SetAxes(fig, x_axis, y_axis, title.c_str(), xlabel.c_str());
  for (size_t i = 0; i < lines.size(); ++i) {
    SetLine(fig, static_cast<int>(i), lines[i].x.data(), 1, lines[i].y.data(), 1, lines[i].x.size(), kPalette[i],
            lines[i].name.c_str());
  }
  fig.flg_legend = 1;
  context_.Bind();
  mjr_rectangle(context_.FullViewport(), 1, 1, 1, 1);
  mjr_figure(context_.FullViewport(), &fig, context_.Con());
  return Finish();
}

}  // namespace xstiff
