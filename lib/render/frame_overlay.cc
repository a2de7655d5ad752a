#include "render/frame_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot/nice_ticks.h"
#include "render/frame_canvas.h"
#include "render/mjv_figure.h"

namespace xstiff {
namespace {

constexpr Rgb kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGrid{215, 215, 215}, kFrameLine{120, 120, 120},
    kSeparator{170, 170, 170}, kBacking{24, 24, 24}, kDivider{217, 217, 217};

// Text drawn and its box remembered.
struct Writer {
  Image& image;
  std::vector<PlacedLabel>* placed;
  FrameFont& font = ThreadFrameFont();
  PixelBox Put(const std::string& text, int px, int x, int y, Rgb colour) {
    const PixelBox box = font.Draw(image, text, px, x, y, colour);
    if (placed) placed->push_back({text, box});
    return box;
  }
};

// "×10⁻⁹ rad/s" for e = -9; the unit alone for e = 0.
std::string UnitText(int e, const std::string& unit) {
  if (e == 0) return unit;
  static const char* const kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string power = e < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(e))) power += kDigits[c - '0'];
  return "×10" + power + " " + unit;
}

// The labels of `a`'s ticks by the one label rule of every figure (plot/nice_ticks.h
// LabelTicks): the digits that tell them apart, in units of 10^e for tiny or huge ranges.
TickLabels LabelsOf(const Axis& a) {
  const double step = (a.hi - a.lo) / (a.ticks - 1);
  std::vector<double> values;
  for (int i = 0; i < a.ticks; ++i) {
    const double k = std::round(a.lo / step) + i;  // the ends are multiples of the step
    values.push_back(k == 0 ? 0.0 : k * step);
  }
  return LabelTicks(values, step);
}

// Pixel of tick i of `ticks` evenly from `from` to `to`.
int TickAt(int from, int to, int i, int ticks) {
  return from + static_cast<int>(std::lround(static_cast<double>(i) * (to - from) / (ticks - 1)));
}

// A tick label centred on `centre` along one axis, kept inside [lo, hi].
int Centred(int centre, int width, int lo, int hi) { return std::clamp(centre - width / 2, lo, std::max(lo, hi - width)); }

void PaintPanel(const PanelPaint& p, int frame_height, Writer& w) {
  const PhaseJoint& j = *p.joint;
  const StateTrajectory& traj = *p.traj;
  const int tpx = FrameTextPx(frame_height), kpx = FrameTickPx(frame_height);
  const int m = std::max(3, tpx / 3);  // margin, pixels
  const PixelBox& b = p.box;
  FillBox(w.image, b, kWhite);
  // panels tile each other and the scene: a thin line marks each panel's top and left edge
  FillBox(w.image, {b.x0, b.y0, b.x1, b.y0 + 1}, kSeparator);
  FillBox(w.image, {b.x0, b.y0, b.x0 + 1, b.y1}, kSeparator);

  const int kline = w.font.Measure("", kpx).Height();
  // rows from the top: the title, the plot, the x tick labels, the x label (bottom right)
  const int title_y = b.y0 + m, xlabel_y = b.y1 - m / 2 - kline, xtick_y = xlabel_y - kline;
  const int top = title_y + w.font.Measure("", tpx).Height() + m / 2 + kline / 2;
  const int bottom = xtick_y - kline / 2 - 1;  // half a tick line above them (the lowest y label)
  if (bottom - top < 2 * kline) return;        // too small a panel to hold a plot (tiny frames)
  // the axis ends sit `pad` pixels inside the plot's frame, so an orbit at its extreme (and
  // the current-point cross there) is not cut by the frame
  const int pad = static_cast<int>(std::max(4.0, tpx / 2.5)) + 1;

  // Both axes: the most ticks (6 down to 3) whose labels keep half a text height apart, the
  // spacing rule of every figure (plot/nice_ticks.h LabelsClear); else the two ends alone.
  // vertical axis: a label is one line high
  Axis ya;
  TickLabels ylabels;
  bool y_ends_only = true;
  for (int k = 6; k >= 3 && y_ends_only; --k) {
    ya = NiceAxis(j.qdot_min, j.qdot_max, k);
    ylabels = LabelsOf(ya);
    std::vector<double> centres;
    for (int i = 0; i < ya.ticks; ++i) centres.push_back(TickAt(0, bottom - top - 2 * pad, i, ya.ticks));
    y_ends_only = !LabelsClear(centres, std::vector<double>(ya.ticks, kline), kline);
  }
  int yw = 0;
  for (const std::string& l : ylabels.labels) yw = std::max(yw, w.font.Measure(l, kpx).Width());
  const int left = b.x0 + m + yw + m / 2;

  // horizontal axis: a label is as wide as its text; the last may reach past the plot by half
  Axis xa;
  TickLabels xlabels;
  std::vector<int> xcentres;
  int right = b.x1 - m;
  bool x_ends_only = true;
  for (int k = 6; k >= 3 && x_ends_only; --k) {
    xa = NiceAxis(j.q_min, j.q_max, k);
    xlabels = LabelsOf(xa);
    right = b.x1 - m - w.font.Measure(xlabels.labels.back(), kpx).Width() / 2;
    if (right - left - 2 * pad <= 2 * kline) continue;  // a narrower last label may leave room
    std::vector<double> centres, widths;
    xcentres.clear();
    for (int i = 0; i < xa.ticks; ++i) {
      const int lw = w.font.Measure(xlabels.labels[i], kpx).Width();
      const int x0 = Centred(TickAt(left + pad, right - pad, i, xa.ticks), lw, b.x0 + m, b.x1 - m);
      xcentres.push_back(x0);
      centres.push_back(x0 + 0.5 * lw);
      widths.push_back(lw);
    }
    x_ends_only = !LabelsClear(centres, widths, kpx);
  }
  if (right - left - 2 * pad <= 2 * kline) return;

  // values below 10⁻³ or from 10⁵ up are labelled in units of 10^e, stated with the unit
  const std::string rate_unit = UnitText(ylabels.exponent, j.angular ? "rad/s" : "m/s");
  const std::string unit = UnitText(xlabels.exponent, j.angular ? "rad" : "m");
  // title: the joint and the vertical axis' quantity, shortened until it fits
  std::string title;
  for (const std::string& t : {j.name + "   dq/dt [" + rate_unit + "]", j.name + " dq/dt [" + rate_unit + "]",
                               j.name + " [" + rate_unit + "]", j.name}) {
    title = t;
    if (w.font.Measure(t, tpx).Width() <= b.Width() - 2 * m) break;
  }
  w.Put(title, tpx, b.x0 + m, title_y, kBlack);
  // the horizontal axis' quantity, bottom right
  const std::string xlabel = "q [" + unit + "]";
  w.Put(xlabel, kpx, b.x1 - m - w.font.Measure(xlabel, kpx).Width(), xlabel_y, kBlack);

  // data area inside the frame: [x0, x1] x [y1, y0] pixels (y down)
  const int x0 = left + pad, x1 = right - pad, y0 = bottom - pad, y1 = top + pad;
  auto px_x = [&](double q) { return x0 + (q - xa.lo) / (xa.hi - xa.lo) * (x1 - x0); };
  auto px_y = [&](double v) { return y0 - (v - ya.lo) / (ya.hi - ya.lo) * (y0 - y1); };

  // grid and frame of the plot area
  for (int i = 0; i < xa.ticks; ++i) {
    const int x = TickAt(x0, x1, i, xa.ticks);
    FillBox(w.image, {x, top, x + 1, bottom}, kGrid);
  }
  for (int i = 0; i < ya.ticks; ++i) {
    const int y = TickAt(y0, y1, i, ya.ticks);
    FillBox(w.image, {left, y, right, y + 1}, kGrid);
  }
  FillBox(w.image, {left, top, right + 1, top + 1}, kFrameLine);
  FillBox(w.image, {left, bottom, right + 1, bottom + 1}, kFrameLine);
  FillBox(w.image, {left, top, left + 1, bottom + 1}, kFrameLine);
  FillBox(w.image, {right, top, right + 1, bottom + 1}, kFrameLine);

  // tick labels: y right-aligned left of the plot, x centred under their ticks (kept inside
  // the panel); only the ends where even three crowd
  for (int i = 0; i < ya.ticks; i += y_ends_only ? ya.ticks - 1 : 1) {
    const int lw = w.font.Measure(ylabels.labels[i], kpx).Width();
    w.Put(ylabels.labels[i], kpx, left - m / 2 - lw, TickAt(y0, y1, i, ya.ticks) - kline / 2, kBlack);
  }
  if (!x_ends_only) {
    for (int i = 0; i < xa.ticks; ++i) w.Put(xlabels.labels[i], kpx, xcentres[i], xtick_y, kBlack);
  } else {
    w.Put(xlabels.labels.front(), kpx, b.x0 + m, xtick_y, kBlack);
    const int lw = w.font.Measure(xlabels.labels.back(), kpx).Width();
    w.Put(xlabels.labels.back(), kpx, b.x1 - m - lw, xtick_y, kBlack);
  }

  // the orbit from the first sample to the current one, evenly decimated (first and last kept)
  const size_t n = std::min(p.upto + 1, traj.Size());
  const size_t points = std::min<size_t>(n, 1000);
  const PixelBox plot{left + 1, top + 1, right, bottom};
  Polyline orbit(plot);
  for (size_t s = 0; s < points; ++s) {
    const size_t k = points == 1 ? 0 : s * (n - 1) / (points - 1);
    const double q = traj.Qpos(k)[j.qposadr], qd = traj.Qvel(k)[j.dofadr];
    if (Plottable(q) && Plottable(qd)) orbit.Add(px_x(q), px_y(qd));
  }
  orbit.Draw(w.image, std::max(1.5, tpx / 9.0), p.colour);
  // the current point: a red plus
  const double q = traj.Qpos(n - 1)[j.qposadr], qd = traj.Qvel(n - 1)[j.dofadr];
  if (Plottable(q) && Plottable(qd)) {
    const double arm = std::max(4.0, tpx / 2.5), cx = px_x(q), cy = px_y(qd);
    Polyline h(plot), v(plot);
    h.Add(cx - arm, cy);
    h.Add(cx + arm, cy);
    v.Add(cx, cy - arm);
    v.Add(cx, cy + arm);
    h.Draw(w.image, 2.0, RgbOf(kMarkerRgb));
    v.Draw(w.image, 2.0, RgbOf(kMarkerRgb));
  }
}

void PaintCaption(const CaptionPaint& c, int frame_height, Writer& w) {
  if (c.lines.empty()) return;
  const int tpx = FrameTextPx(frame_height);
  const int m = std::max(3, tpx / 3);
  const int line = w.font.Measure("", tpx).Height();
  int width = 0;
  for (const std::string& s : c.lines) width = std::max(width, w.font.Measure(s, tpx).Width());
  const PixelBox backing{c.scene.x0 + m, c.scene.y0 + m, std::min(c.scene.x1, c.scene.x0 + 3 * m + width),
                         std::min(c.scene.y1, c.scene.y0 + 2 * m + static_cast<int>(c.lines.size()) * line)};
  FillBox(w.image, backing, kBacking);
  for (size_t i = 0; i < c.lines.size(); ++i) {
    w.Put(c.lines[i], tpx, backing.x0 + m, backing.y0 + m / 2 + static_cast<int>(i) * line, kWhite);
  }
}

}  // namespace

int FrameTextPx(int frame_height) { return std::max(11, frame_height / 36); }
int FrameTickPx(int frame_height) { return std::max(10, static_cast<int>(std::lround(0.85 * FrameTextPx(frame_height)))); }

std::string TickLabel(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  std::string s = text;
  // "-0.0" reads as a value below zero; it is zero
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

void PaintOverlay(const FrameOverlay& overlay, Image& image, std::vector<PlacedLabel>* placed) {
  Writer w{image, placed};
  for (const PanelPaint& p : overlay.panels) PaintPanel(p, overlay.frame_height, w);
  for (const CaptionPaint& c : overlay.captions) PaintCaption(c, overlay.frame_height, w);
  for (const PixelBox& d : overlay.dividers) FillBox(image, d, kDivider);
}

}  // namespace xstiff
