#include "render/mjv_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

namespace xstiff {

std::unique_ptr<mjvFigure> NewFigure() {
  auto fig = std::make_unique<mjvFigure>();
  mjv_defaultFigure(fig.get());
  return fig;
}

void PaperStyle(mjvFigure& fig, bool in_frame) {
  const float figure[4] = {1, 1, 1, 1};
  const float pane[4] = {1, 1, 1, 1};
  const float legend[4] = {1, 1, 1, 0.9f};
  std::memcpy(fig.figurergba, figure, sizeof(figure));
  std::memcpy(fig.panergba, pane, sizeof(pane));
  std::memcpy(fig.legendrgba, legend, sizeof(legend));
  const float text[3] = {0, 0, 0};
  const float grid[3] = {0.78f, 0.78f, 0.78f};
  std::memcpy(fig.textrgb, text, sizeof(text));
  std::memcpy(fig.gridrgb, grid, sizeof(grid));
  fig.linewidth = in_frame ? 2.0f : 3.0f;
  fig.gridwidth = 1.0f;
  fig.flg_extend = 0;  // fixed ranges: axes do not jump from frame to frame
  fig.flg_legend = 0;
  fig.flg_ticklabel[0] = fig.flg_ticklabel[1] = 1;
  // clear all text and lines: mjr_figure reads title and legend names past the first NUL
  // (it splits titles at double spaces), so a shorter title would show the old one's tail
  std::memset(fig.title, 0, sizeof(fig.title));
  std::memset(fig.xlabel, 0, sizeof(fig.xlabel));
  std::memset(fig.linename, 0, sizeof(fig.linename));
  for (int i = 0; i < mjMAXLINE; ++i) fig.linepnt[i] = 0;
}

namespace {

// [lo, hi] as floats of nonzero width: mjr_figure divides by the range (a span of 1e-5 at 1e10
// is zero in float)
void SetRange(float range[2], double lo, double hi) {
  float a = static_cast<float>(lo), b = static_cast<float>(hi);
  if (!(b > a)) {
    const float pad = 1e-3f * std::max(1.0f, std::fabs(a));
    a -= pad;
    b = a + 2 * pad;
  }
  range[0] = a;
  range[1] = b;
}

}  // namespace

void SetAxes(mjvFigure& fig, const Axis& x, const Axis& y, const char* title,
             const char* xlabel) {
  SetRange(fig.range[0], x.lo, x.hi);
  SetRange(fig.range[1], y.lo, y.hi);
  fig.gridsize[0] = x.ticks;
  fig.gridsize[1] = y.ticks;
  std::snprintf(fig.xformat, sizeof(fig.xformat), "%%.%df", x.decimals);
  std::snprintf(fig.yformat, sizeof(fig.yformat), "%%.%df", y.decimals);
  // the widest y label, so MuJoCo reserves enough room left of the axis
  std::snprintf(fig.minwidth, sizeof(fig.minwidth), fig.yformat,
                std::fabs(y.lo) > std::fabs(y.hi) ? y.lo : y.hi);
  std::snprintf(fig.title, sizeof(fig.title), "%s", title ? title : "");
  std::snprintf(fig.xlabel, sizeof(fig.xlabel), "%s", xlabel ? xlabel : "");
}

void SetLine(mjvFigure& fig, int line, const double* x, size_t x_stride, const double* y,
             size_t y_stride, size_t n, const float rgb[3], const char* name) {
  // the drawable samples; a diverged run's NaN rows are left out
  std::vector<size_t> drawable;
  drawable.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    if (Plottable(x[k * x_stride]) && Plottable(y[k * y_stride])) drawable.push_back(k);
  }
  const size_t m = drawable.size();
  const size_t points = std::min<size_t>(m, mjMAXLINEPNT);
  for (size_t i = 0; i < points; ++i) {
    // even decimation by index: deterministic and keeps both ends
    const size_t k = drawable[points > 1 ? i * (m - 1) / (points - 1) : 0];
    fig.linedata[line][2 * i] = static_cast<float>(x[k * x_stride]);
    fig.linedata[line][2 * i + 1] = static_cast<float>(y[k * y_stride]);
  }
  fig.linepnt[line] = static_cast<int>(points);
  std::memcpy(fig.linergb[line], rgb, 3 * sizeof(float));
  std::snprintf(fig.linename[line], sizeof(fig.linename[line]), "%s", name ? name : "");
}

void SetMarker(mjvFigure& fig, int line, double x, double y, const Axis& xa, const Axis& ya,
               const float rgb[3]) {
  fig.linename[line][0] = '\0';
  if (!Plottable(x) || !Plottable(y)) {
    fig.linepnt[line] = 0;
    return;
  }
  const float dx = static_cast<float>(0.04 * (xa.hi - xa.lo));
  const float dy = static_cast<float>(0.04 * (ya.hi - ya.lo));
  const float fx = static_cast<float>(x), fy = static_cast<float>(y);
  // one polyline: left-right stroke, back to the centre, then down-up stroke
  const float pts[5][2] = {{fx - dx, fy}, {fx + dx, fy}, {fx, fy}, {fx, fy - dy}, {fx, fy + dy}};
  for (int i = 0; i < 5; ++i) {
    fig.linedata[line][2 * i] = pts[i][0];
    fig.linedata[line][2 * i + 1] = pts[i][1];
  }
  fig.linepnt[line] = 5;
  std::memcpy(fig.linergb[line], rgb, 3 * sizeof(float));
}

}  // namespace xstiff
