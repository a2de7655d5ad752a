#include "plot/paper_plot.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <cctype>
#include <mutex>
#include <sstream>

#include "common/errors.h"
#include "record/atomic_file.h"
#include "plot/paper_layout.h"

namespace xstiff {
namespace {

// Okabe-Ito colours, each of its own grey level. Colour says what a line is: style 0 is
// coupled, 1 uncoupled in every figure (plot/paper_figure.h), the others joints and
// quantities. Every line has one thin width, in points in every format (a PNG's pen width is
// in pixels: scaled). Dashes are cut here, one plline per dash: PLplot's own (pllsty) emit
// one SVG path per data segment, megabytes for a long run.
struct Rgb {
  int r, g, b;
};
constexpr Rgb kColours[kPaperStyles] = {
    {0, 114, 178},    // blue: coupled
    {213, 94, 0},     // vermillion: uncoupled
    {0, 0, 0},        // black
    {230, 159, 0},    // orange
    {0, 158, 115},    // green
    {204, 121, 167},  // purple
    {110, 110, 110},  // grey
    {86, 180, 233},   // sky blue
    {200, 200, 200},  // light grey: a band under other lines (the slingshot's drawn stretch)
};
// mm on, off, on, off; all zero: solid (PaperSeries::dash indexes this)
constexpr double kDashes[][4] = {{0, 0, 0, 0}, {3.0, 1.5, 3.0, 1.5}, {1.0, 1.0, 1.0, 1.0}, {4.0, 1.2, 1.0, 1.2}};
constexpr int kDashKinds = sizeof(kDashes) / sizeof(kDashes[0]);
static_assert(kDashKinds == kPaperDashes, "plot/paper_figure.h names the dash patterns drawn here");
constexpr double kLinePt = 0.75;   // every data line (print keeps lines from about 0.5 pt)
constexpr double kFramePt = 0.5, kGridPt = 0.3, kBoundPt = 0.6;
constexpr int kText = 1, kGrid = 2, kShade = 3, kFirstStyle = 4;  // colour map 0 entries
constexpr double kMmPerPt = 25.4 / 72;
constexpr double kPngScale = 2.0;  // PNG pixels per point: 144 dpi
constexpr size_t kMaxPoints = 4000;  // per series, before thinning to kMinStepMm
constexpr double kMinStepMm = 0.3;   // on the page, between the points of a line

std::mutex& PlplotMutex() {
  static std::mutex m;
  return m;
}

const double* DashesOf(int dash) { return kDashes[std::clamp(dash, 0, kDashKinds - 1)]; }

// the pen width of `pt` points in this format's device units
double Pen(double pt, double scale) { return pt * scale; }

void UseStyle(int style, double scale) {
  plcol0(kFirstStyle + std::clamp(style, 0, kPaperStyles - 1));
  pllsty(1);
  plwidth(Pen(kLinePt, scale));
}

// mm on the page per unit of data, for cutting dashes of a fixed length.
struct MmPerUnit {
  double x = 1, y = 1;
};

// A polyline (world coordinates) cut into the style's dashes, each dash one plline.
void DashedLine(const std::vector<PLFLT>& xs, const std::vector<PLFLT>& ys, const double* dashes, MmPerUnit mm) {
  if (xs.size() < 2) return;
  if (dashes[0] <= 0) {
    plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    return;
  }
  int phase = 0;
  double left = dashes[0];  // mm still to go in this phase
  std::vector<PLFLT> dx = {xs[0]}, dy = {ys[0]};
  for (size_t k = 1; k < xs.size(); ++k) {
    double ax = xs[k - 1], ay = ys[k - 1];
    double seg = std::hypot((xs[k] - ax) * mm.x, (ys[k] - ay) * mm.y);
    while (seg > left) {
      // the phase ends inside this segment
      const double f = left / seg;
      ax += f * (xs[k] - ax);
      ay += f * (ys[k] - ay);
      seg -= left;
      if (phase % 2 == 0) {
        dx.push_back(ax), dy.push_back(ay);
        plline(static_cast<PLINT>(dx.size()), dx.data(), dy.data());
      }
      dx.assign(1, ax), dy.assign(1, ay);
      phase = (phase + 1) % 4;
      left = dashes[phase];
    }
    left -= seg;
    if (phase % 2 == 0) dx.push_back(xs[k]), dy.push_back(ys[k]);
  }
  if (phase % 2 == 0 && dx.size() >= 2) plline(static_cast<PLINT>(dx.size()), dx.data(), dy.data());
}

// The finite runs of a series, evenly decimated to at most kMaxPoints, first and last kept.
void DrawSeries(const PaperSeries& s, MmPerUnit mm) {
  const size_t n = std::min(s.x.size(), s.y.size());
  if (n == 0) return;
  const size_t stride = std::max<size_t>(1, (n + kMaxPoints - 1) / kMaxPoints);
  std::vector<PLFLT> xs, ys;
  auto flush = [&] {
    DashedLine(xs, ys, DashesOf(s.dash), mm);
    xs.clear();
    ys.clear();
  };
  auto add = [&](size_t k) {
    if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) {
      // points closer than kMinStepMm to the last one kept add nothing a reader can see
      const bool last = k + stride >= n;
      if (!xs.empty() && !last && std::hypot((s.x[k] - xs.back()) * mm.x, (s.y[k] - ys.back()) * mm.y) < kMinStepMm) return;
      xs.push_back(s.x[k]);
      ys.push_back(s.y[k]);
    } else {
      flush();  // a gap where the run diverged
    }
  };
  for (size_t k = 0; k < n; k += stride) add(k);
  if ((n - 1) % stride != 0) add(n - 1);
  flush();
  for (size_t k = 0; s.points && k < n; ++k) {
    if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
    PLFLT x = s.x[k], y = s.y[k];
    plssym(0, 0.7);
    plpoin(1, &x, &y, 4);
  }
  if (s.marker && std::isfinite(s.x[n - 1]) && std::isfinite(s.y[n - 1])) {
    PLFLT x = s.x[n - 1], y = s.y[n - 1];
    plssym(0, 0.8);
    plpoin(1, &x, &y, 4);
  }
}

const char* Device(FigureFormat f) {
  return f == FigureFormat::kSvg ? "svgcairo" : f == FigureFormat::kPdf ? "pdfcairo" : "pngcairo";
}

// Whether PLplot has the driver: without it plinit would ask on stdin for another device.
bool HasDevice(const char* name) {
  std::vector<const char*> menus(128), names(128);
  const char** m = menus.data();
  const char** n = names.data();
  int count = static_cast<int>(names.size());
  plgDevs(&m, &n, &count);
  for (int i = 0; i < count; ++i) {
    if (std::strcmp(n[i], name) == 0) return true;
  }
  return false;
}

void Draw(const std::string& path, const FigurePlacement& place, const PaperFigure& fig, FigureFormat format) {
  const double scale = format == FigureFormat::kPng ? kPngScale : 1.0;
  if (!HasDevice(Device(format))) {
    throw RunError(path + ": PLplot has no " + Device(format) +
                   " driver; install plplot-driver-cairo (scripts/install_deps.sh)");
  }
  plsdev(Device(format));
  plsfnam(path.c_str());
  plspage(0, 0, static_cast<PLINT>(std::lround(place.width_pt * scale)),
          static_cast<PLINT>(std::lround(place.height_pt * scale)), 0, 0);
  plscolbg(255, 255, 255);
  plscol0(kText, 0, 0, 0);
  plscol0(kGrid, 215, 215, 215);
  plscol0(kShade, 222, 222, 222);  // light enough for the lines, dark enough for print
  for (int s = 0; s < kPaperStyles; ++s) plscol0(kFirstStyle + s, kColours[s].r, kColours[s].g, kColours[s].b);
  plinit();
  pladv(0);
  const double h = place.char_mm * scale;
  plschr(h, 1.0);

  for (size_t i = 0; i < place.panels.size(); ++i) {
    const PanelPlacement& p = place.panels[i];
    plvpor(p.x0, p.x1, p.y0, p.y1);
    plwind(p.x.lo, p.x.hi, p.y.lo, p.y.hi);
    // grid, data, then the frame and its ticks (multiples of the step, as p.x.values)
    const PaperPanel& panel = fig.panels[i];
    // the push, guide and hold intervals as light bands behind everything (time panels)
    if (panel.time_axis) {
      plcol0(kShade);
      std::vector<PaperInterval> shaded = fig.intervals;
      shaded.insert(shaded.end(), panel.intervals.begin(), panel.intervals.end());
      for (const PaperInterval& in : shaded) {
        const double t0 = std::max(in.t0, p.x.lo), t1 = std::min(in.t1, p.x.hi);
        if (!(t1 > t0)) continue;
        PLFLT bx[4] = {t0, t1, t1, t0}, by[4] = {p.y.lo, p.y.lo, p.y.hi, p.y.hi};
        plfill(4, bx, by);
      }
    }
    plcol0(kGrid);
    pllsty(1);
    plwidth(Pen(kGridPt, scale));
    plbox("g", p.x.step, 0, "g", p.y.step, 0);
    const MmPerUnit mm{(p.x1 - p.x0) * place.width_pt * kMmPerPt / (p.x.hi - p.x.lo),
                       (p.y1 - p.y0) * place.height_pt * kMmPerPt / (p.y.hi - p.y.lo)};
    // a control's bounds: grey dashed lines across
    plcol0(kFirstStyle + 6);
    plwidth(Pen(kBoundPt, scale));
    for (double b : panel.y_bounds) {
      if (b < p.y.lo || b > p.y.hi) continue;
      DashedLine({p.x.lo, p.x.hi}, {b, b}, kDashes[1], mm);
    }
    for (const PaperSeries& s : panel.series) {
      UseStyle(s.style, scale);
      if (s.width_pt > 0) plwidth(Pen(s.width_pt, scale));
      DrawSeries(s, mm);
    }
    plcol0(kText);
    pllsty(1);
    plwidth(Pen(kFramePt, scale));
    plbox("bct", p.x.step, 0, "bct", p.y.step, 0);
  }

  // text and legend samples in page fractions, where PlaceFigure put their boxes
  plvpor(0, 1, 0, 1);
  plwind(0, 1, 0, 1);
  for (const LegendSample& s : place.samples) {
    UseStyle(s.style, scale);
    if (s.width_pt > 0) plwidth(Pen(s.width_pt, scale));
    DashedLine({s.x0, s.x1}, {s.y, s.y}, DashesOf(s.dash), {place.width_pt * kMmPerPt, place.height_pt * kMmPerPt});
    if (s.marker) {
      PLFLT mx = 0.5 * (s.x0 + s.x1), my = s.y;
      plssym(0, 0.8);
      plpoin(1, &mx, &my, 4);
    }
  }
  plcol0(kText);
  for (const PlacedText& t : place.texts) {
    plschr(h * t.scale, 1.0);
    plptex(t.x, t.y, t.vertical ? 0 : 1, t.vertical ? 1 : 0, t.just, t.text.c_str());
  }
  plend();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

PaperLayout LayOutPaperFigure(const PaperFigure& fig) {
  PaperLayout layout;
  for (const PlacedText& t : PlaceFigure(fig).texts) layout.boxes.push_back(t.box);
  return layout;
}

std::string FixPdfDates(std::string pdf) {
  for (const char* key : {"/CreationDate (D:", "/ModDate (D:"}) {
    for (size_t at = pdf.find(key); at != std::string::npos; at = pdf.find(key, at + 1)) {
      const size_t first = at + std::char_traits<char>::length(key);
      const size_t close = pdf.find(')', first);
      if (close == std::string::npos) break;
      // D:YYYYMMDDHHmmSS then an optional zone: digits become the fixed date, the rest stays
      const char fixed[] = "20000101000000";
      for (size_t k = first, f = 0; k < close && f < sizeof(fixed) - 1; ++k, ++f) {
        if (pdf[k] >= '0' && pdf[k] <= '9') pdf[k] = fixed[f];
      }
      // the zone (e.g. +01'00' or Z) becomes Z-like zeros
      for (size_t k = first + sizeof(fixed) - 1; k < close; ++k) {
        if (pdf[k] >= '0' && pdf[k] <= '9') pdf[k] = '0';
      }
    }
  }
  return pdf;
}

std::string FixSvgSurfaceIds(const std::string& svg) {
  // cairo numbers its surfaces process-wide: "surface201" for the 201st of the process
  std::string out;
  std::map<std::string, int> ids;
  size_t at = 0;
  for (size_t hit = svg.find("surface", at); hit != std::string::npos; hit = svg.find("surface", at)) {
    size_t end = hit + 7;
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    out.append(svg, at, hit - at);
    if (end == hit + 7) {
      out += "surface";
    } else {
      const auto [it, added] = ids.emplace(svg.substr(hit + 7, end - hit - 7), static_cast<int>(ids.size()) + 1);
      out += "surface" + std::to_string(it->second);
    }
    at = end;
  }
  out.append(svg, at, std::string::npos);
  return out;
}

PaperLayout WritePaperFigure(const std::string& path, const PaperFigure& fig, FigureFormat format) {
  const FigurePlacement place = PlaceFigure(fig);
  // PLplot writes the file itself: into a temporary beside it, then in place atomically
  const std::string scratch = path + ".plplot";
  {
    std::lock_guard<std::mutex> lock(PlplotMutex());
    Draw(scratch, place, fig, format);
  }
  std::string bytes = ReadAll(scratch);
  std::remove(scratch.c_str());
  if (bytes.empty()) throw RunError(path + ": PLplot wrote nothing");
  if (format == FigureFormat::kPdf) bytes = FixPdfDates(std::move(bytes));
  if (format == FigureFormat::kSvg) bytes = FixSvgSurfaceIds(bytes);
  WriteFileAtomic(path, bytes);
  PaperLayout layout;
  for (const PlacedText& t : place.texts) layout.boxes.push_back(t.box);
  return layout;
}

}  // namespace xstiff
