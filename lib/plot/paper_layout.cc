#include "plot/paper_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

namespace xstiff {
namespace {

constexpr double kMmPerPt = 25.4 / 72;
constexpr double kCharWidth = 0.85;   // of h, per character of a label
constexpr double kHalfHeight = 0.7;   // of h, a line of text around its centre
constexpr double kTitleScale = 1.15;  // a figure title (the paper figures have none)
constexpr double kMaxPageHeightPt = 9 * 72;  // a journal page's text height, about

// Finite data range of one coordinate over a panel's series.
void Range(const PaperPanel& p, bool x, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const PaperSeries& s : p.series) {
    for (double v : x ? s.x : s.y) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi) lo = 0, hi = 1;
  const double fixed_lo = x ? p.x_min : p.y_min, fixed_hi = x ? p.x_max : p.y_max;
  if (std::isfinite(fixed_lo) && std::isfinite(fixed_hi) && fixed_lo <= fixed_hi) lo = fixed_lo, hi = fixed_hi;
}

// A tick label's width in character heights: DejaVu Sans advances a digit 0.636 em (0.85 h),
// '.' 0.318 em and '-' 0.361 em (0.42 h, 0.48 h); any other character counts as a digit.
// Counting '.' and '-' as digits left a column-wide panel of q ∈ ±0.4 rad one tick.
double TickWidth(const std::string& label) {
  double w = 0;
  for (size_t i = 0; i < label.size(); ++i) {
    const unsigned char c = label[i];
    if (c == '#' && i + 1 < label.size() && (label[i + 1] == 'u' || label[i + 1] == 'd')) {
      ++i;
      continue;
    }
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte
    w += c == '.' ? 0.42 : c == '-' ? 0.48 : kCharWidth;
  }
  return w;
}

double LongestLabel(const TickAxis& a) {
  double n = 0;
  for (const std::string& l : a.labels) n = std::max(n, TickWidth(l));
  return n / kCharWidth;  // in characters of kCharWidth
}

struct Page {
  double w_mm, h_mm, h;  // page size and character height, mm
  double fx(double mm) const { return mm / w_mm; }
  double fy(double mm) const { return mm / h_mm; }
};

PlacedText Text(const Page& page, double x, double y, double just, bool vertical, double scale, std::string text,
                const std::string& kind) {
  PlacedText t{x, y, just, vertical, scale, std::move(text), {}};
  const bool tick = kind == "xtick" || kind == "ytick";
  const double len = (tick ? TickWidth(t.text) : VisibleLength(t.text) * kCharWidth) * page.h * scale;  // mm along it
  const double half = kHalfHeight * page.h * scale;                         // mm across it
  if (!vertical) {
    t.box = {x - just * page.fx(len), y - page.fy(half), x + (1 - just) * page.fx(len), y + page.fy(half), t.text, kind};
  } else {
    t.box = {x - page.fx(half), y - just * page.fy(len), x + page.fx(half), y + (1 - just) * page.fy(len), t.text, kind};
  }
  return t;
}

// Every other tick label of `a` (those of the zero tick's parity, else of the first's); the two
// ends where that would leave fewer than two. The step stays: the grid and tick marks are still
// drawn at every multiple of it (plbox), only the labels thin.
TickAxis EveryOtherTick(const TickAxis& a) {
  size_t parity = 0;
  for (size_t k = 0; k < a.values.size(); ++k) parity = a.values[k] == 0 ? k % 2 : parity;
  TickAxis out = a;
  out.values.clear();
  out.labels.clear();
  std::vector<size_t> kept;
  for (size_t k = parity; k < a.values.size(); k += 2) kept.push_back(k);
  if (kept.size() < 2) kept = {0, a.values.size() - 1};
  for (size_t k : kept) out.values.push_back(a.values[k]), out.labels.push_back(a.labels[k]);
  return out;
}

// The one thinning of an axis: from `ticks(first_step)`, coarser 1-2-5 steps until `clear`
// holds. Never to a single tick: where the next step would leave one (a small range in a
// narrow panel: fig02_gravity's ±0.04 rad), every other tick of the last step is kept instead,
// down to the two ends.
TickAxis Thinned(const std::function<TickAxis(double)>& ticks, const std::function<bool(const TickAxis&)>& clear,
                 double first_step) {
  TickAxis a = ticks(first_step);
  for (int guard = 0; guard < 20 && !clear(a); ++guard) {
    const TickAxis coarser = ticks(NextNiceStep(a.step));
    if (a.values.size() >= 2 && coarser.values.size() < 2) {
      while (a.values.size() > 2 && !clear(a)) a = EveryOtherTick(a);
      break;
    }
    a = coarser;
  }
  return a;
}

// x ticks thinned until neighbouring labels keep half a character height apart (LabelsClear).
TickAxis XTicks(const Page& page, double lo, double hi, double x0, double x1, bool log) {
  // a log axis (values are log10), as YTicks: whole powers of ten, labelled 10^k
  auto ticks = [&](double step) {
    TickAxis a = NiceTicks(lo, hi, 6, step);
    if (log) {
      for (size_t k = 0; k < a.values.size(); ++k) a.labels[k] = "10#u" + std::to_string(std::lround(a.values[k])) + "#d";
      a.exponent = 0;
    }
    return a;
  };
  auto clear = [&](const TickAxis& a) {
    std::vector<double> centres, widths;
    for (size_t k = 0; k < a.values.size(); ++k) {
      centres.push_back((a.values[k] - a.lo) / (a.hi - a.lo) * (x1 - x0));
      widths.push_back(page.fx(page.h * TickWidth(a.labels[k])));
    }
    return LabelsClear(centres, widths, page.fx(page.h));
  };
  return Thinned(ticks, clear, log ? 1 : 0);
}

// y ticks thinned until neighbouring labels keep half a character height apart. A log axis
// (values are log10): whole powers of ten, labelled 10^k.
TickAxis YTicks(const Page& page, double lo, double hi, double y0, double y1, bool log) {
  auto clear = [&](const TickAxis& a) {
    std::vector<double> centres;
    for (double v : a.values) centres.push_back((v - a.lo) / (a.hi - a.lo) * (y1 - y0));
    const std::vector<double> heights(a.values.size(), page.fy(2 * kHalfHeight * page.h));
    return LabelsClear(centres, heights, page.fy(page.h));
  };
  TickAxis a = Thinned([&](double step) { return NiceTicks(lo, hi, 6, step); }, clear, log ? 1 : 0);
  if (log) {
    for (size_t k = 0; k < a.values.size(); ++k) a.labels[k] = "10#u" + std::to_string(std::lround(a.values[k])) + "#d";
    a.exponent = 0;
  }
  return a;
}

// Categories at 1..n, each labelled with its name (a sweep's push directions, not 1.5, 2.5).
TickAxis CategoryTicks(const std::vector<std::string>& names) {
  TickAxis a;
  a.lo = 0.5;
  a.hi = names.size() + 0.5;
  a.step = 1;
  for (size_t k = 0; k < names.size(); ++k) a.values.push_back(k + 1.0), a.labels.push_back(names[k]);
  return a;
}

struct Entry {
  std::string label;
  int style;
  bool marker;
  int dash;
  double width_pt;
};

std::vector<Entry> LegendEntries(const PaperFigure& fig) {
  std::vector<Entry> entries;
  for (const PaperPanel& p : fig.panels) {
    for (const PaperSeries& s : p.series) {
      if (s.label.empty()) continue;
      const bool seen = std::any_of(entries.begin(), entries.end(),
                                    [&](const Entry& e) { return e.label == s.label && e.style == s.style && e.dash == s.dash; });
      if (!seen) entries.push_back({s.label, s.style, s.marker, s.dash, s.width_pt});
    }
  }
  return entries;
}

}  // namespace

double VisibleLength(const std::string& text) {
  double n = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = text[i];
    if (c == '#' && i + 1 < text.size() && (text[i + 1] == 'u' || text[i + 1] == 'd')) {
      ++i;
      continue;
    }
    if ((c & 0xC0) != 0x80) n += 1;  // not a UTF-8 continuation byte
  }
  return n;
}

namespace {

// An axis label with its ticks' power of ten inside the unit's parentheses, "q̇ (×10^-9 rad/s)",
// shorter than a second pair of them (a column's panel has room for about 20 characters).
std::string WithExponent(const std::string& label, int exponent) {
  if (exponent == 0) return label;
  const size_t open = label.rfind('(');
  if (open == std::string::npos || label.empty() || label.back() != ')') return label + ExponentSuffix(exponent);
  return label.substr(0, open + 1) + "×10#u" + std::to_string(exponent) + "#d " + label.substr(open + 1);
}

// A row's height when the figure does not say: the panel's data area a little less high than
// wide, high enough for the longest y label (and the ×10^k it may get), plus the text around
// it (ticks and label below, the title above); all rows within `max_pt` (a journal's page).
double RowHeightPt(const PaperFigure& fig, double h_pt, double max_pt) {
  if (fig.row_height_pt > 0) return fig.row_height_pt;
  const double cell_w = fig.width_pt / std::max(fig.columns, 1);
  const double data_w = cell_w - 11.0 * h_pt;  // tick labels and the y label left, a margin right
  double label = 0;  // the longest y label, with the power of ten its ticks will need
  for (const PaperPanel& p : fig.panels) {
    double lo, hi;
    Range(p, false, lo, hi);
    label = std::max(label, VisibleLength(WithExponent(p.y_label, NiceTicks(lo, hi).exponent)));
  }
  const double fits_label = label * kCharWidth * h_pt + h_pt;
  const double data_h = std::max(std::min(std::max(0.8 * data_w, 55.0), max_pt / std::max(fig.rows, 1) - 7.0 * h_pt), fits_label);
  return data_h + 7.0 * h_pt;
}

// The legend's rows below the panels, left to right, wrapped at the page width (mm).
std::vector<std::vector<const Entry*>> LegendRows(const std::vector<Entry>& entries, double page_w_mm, double h,
                                                  double sample_mm) {
  std::vector<std::vector<const Entry*>> rows(1);
  double used = 0.8 * h;
  for (const Entry& e : entries) {
    const double w = sample_mm + 0.6 * h + VisibleLength(e.label) * kCharWidth * h + 1.6 * h;
    if (used + w > page_w_mm && !rows.back().empty()) rows.emplace_back(), used = 0.8 * h;
    rows.back().push_back(&e);
    used += w;
  }
  return rows;
}

}  // namespace

// A panel's cell on the page (fractions): its column's and row's share of the panel area.
struct Cell {
  double x0, x1, y0, y1;
};

// The panel's viewport and ticks within its cell. The margins come from the labels the ticks
// need, and the ticks from the viewport, so two passes; `pinned_x` (an aligned column's edges,
// x0 and x1) replaces the second pass's left and right edges with the column's, and its ticks
// are fitted between those.
PanelPlacement FitPanel(const Page& page, const PaperPanel& p, const Cell& cell, const double* pinned_x) {
  const double h = page.h;
  double xlo, xhi, ylo, yhi;
  Range(p, true, xlo, xhi);
  Range(p, false, ylo, yhi);
  PanelPlacement placed{};
  double vx0 = cell.x0 + page.fx(8 * h), vx1 = cell.x1 - page.fx(2 * h);
  const double vy0 = cell.y0 + page.fy(4.6 * h), vy1 = cell.y1 - page.fy(p.title.empty() ? 0.8 * h : 2.6 * h);
  const int passes = pinned_x ? 3 : 2;
  for (int pass = 0; pass < passes; ++pass) {
    if (pass == 2) vx0 = pinned_x[0], vx1 = pinned_x[1];
    double axlo = xlo, axhi = xhi, aylo = ylo, ayhi = yhi;
    if (p.equal_aspect) {
      // the same mm per unit on both axes: widen the range that is too narrow for its side
      const double w_mm = (vx1 - vx0) * page.w_mm, h_mm = (vy1 - vy0) * page.h_mm;
      const double sx = std::max(axhi - axlo, 1e-9) / w_mm, sy = std::max(ayhi - aylo, 1e-9) / h_mm;
      if (sx > sy && p.y_magnitude) {
        ayhi = std::max(aylo, 0.0) + sx * h_mm;
        aylo = std::max(aylo, 0.0);
      } else if (sx > sy) {
        const double mid = 0.5 * (aylo + ayhi), half = 0.5 * sx * h_mm;
        aylo = mid - half, ayhi = mid + half;
      } else {
        const double mid = 0.5 * (axlo + axhi), half = 0.5 * sy * w_mm;
        axlo = mid - half, axhi = mid + half;
      }
    }
    placed.y = YTicks(page, aylo, ayhi, vy0, vy1, p.y_log);
    placed.x = p.x_categories.empty() ? XTicks(page, axlo, axhi, vx0, vx1, p.x_log) : CategoryTicks(p.x_categories);
    if (pass == 2) break;
    // y label, gap, tick labels, gap; the last x label may reach half its width past the axis
    vx0 = cell.x0 + page.fx(0.6 * h + 1.4 * h + 0.6 * h + LongestLabel(placed.y) * kCharWidth * h + 0.6 * h);
    const double last = placed.x.labels.empty() ? 0 : TickWidth(placed.x.labels.back()) / kCharWidth;
    vx1 = cell.x1 - page.fx(std::max(1.0 * h, 0.5 * last * kCharWidth * h + 0.6 * h));
  }
  placed.x0 = vx0, placed.x1 = vx1, placed.y0 = vy0, placed.y1 = vy1;
  return placed;
}

// The panel's texts: tick labels, axis labels (with their ticks' power of ten) and the title.
void PlacePanelTexts(const Page& page, const PaperPanel& p, const Cell& cell, const PanelPlacement& placed,
                     std::vector<PlacedText>& texts) {
  const double h = page.h;
  const double vx0 = placed.x0, vx1 = placed.x1, vy0 = placed.y0, vy1 = placed.y1;
  for (size_t k = 0; k < placed.x.values.size(); ++k) {
    const double x = vx0 + (placed.x.values[k] - placed.x.lo) / (placed.x.hi - placed.x.lo) * (vx1 - vx0);
    texts.push_back(Text(page, x, vy0 - page.fy(1.45 * h), 0.5, false, 1, placed.x.labels[k], "xtick"));
  }
  for (size_t k = 0; k < placed.y.values.size(); ++k) {
    const double y = vy0 + (placed.y.values[k] - placed.y.lo) / (placed.y.hi - placed.y.lo) * (vy1 - vy0);
    texts.push_back(Text(page, vx0 - page.fx(0.6 * h), y, 1, false, 1, placed.y.labels[k], "ytick"));
  }
  // under the data, kept inside the panel's cell when it is wider than the data
  const std::string x_label = WithExponent(p.x_label, placed.x.exponent);
  const double half = 0.5 * page.fx(VisibleLength(x_label) * kCharWidth * h);
  const double centre = 0.5 * (cell.x0 + cell.x1);
  const double x_mid = std::clamp(0.5 * (vx0 + vx1), std::min(cell.x0 + half, centre), std::max(cell.x1 - half, centre));
  texts.push_back(Text(page, x_mid, vy0 - page.fy(3.4 * h), 0.5, false, 1, x_label, "xlabel"));
  texts.push_back(Text(page, cell.x0 + page.fx(1.3 * h), 0.5 * (vy0 + vy1), 0.5, true, 1,
                       WithExponent(p.y_label, placed.y.exponent), "ylabel"));
  if (!p.title.empty()) {
    // the long title where it fits over the panel's cell, else the short one
    const bool wide = page.fx(VisibleLength(p.title) * kCharWidth * h) > cell.x1 - cell.x0 - page.fx(0.8 * h);
    const std::string& fits = !p.short_title.empty() && wide ? p.short_title : p.title;
    texts.push_back(Text(page, centre, vy1 + page.fy(1.6 * h), 0.5, false, 1, fits, "title"));
  }
}

FigurePlacement PlaceFigure(const PaperFigure& fig) {
  FigurePlacement out;
  out.char_mm = kPaperCharMm;
  out.font_pt = kPaperCharMm * kFontPtPerCharMm;
  const double h = kPaperCharMm, h_pt = h / kMmPerPt;
  const std::vector<Entry> entries = LegendEntries(fig);
  const double sample_mm = 3.2 * h, row_mm = 1.9 * h;
  out.width_pt = fig.width_pt;
  const double w_mm = out.width_pt * kMmPerPt;
  const auto legend_rows = LegendRows(entries, w_mm, h, sample_mm);
  const bool below = !entries.empty() && fig.legend == LegendPlace::kBelow;
  const double legend_mm = below ? legend_rows.size() * row_mm + 0.6 * h : 0;
  const double title_mm = fig.title.empty() ? 0 : 2.4 * h;
  const double extra_pt = (legend_mm + title_mm) / kMmPerPt;
  out.height_pt = fig.height_pt > 0 ? fig.height_pt
                                    : RowHeightPt(fig, h_pt, kMaxPageHeightPt - extra_pt) * std::max(fig.rows, 1) + extra_pt;
  const Page page{w_mm, out.height_pt * kMmPerPt, h};

  // the figure title on top (if any), the legend to the right or below, the panels between
  double top = 1, right = 1, bottom = 0;
  if (!fig.title.empty()) {
    top = 1 - page.fy(title_mm);
    out.texts.push_back(Text(page, 0.5, 1 - page.fy(1.2 * h), 0.5, false, kTitleScale, fig.title, "title"));
  }
  if (!entries.empty() && fig.legend == LegendPlace::kRight) {
    double longest = 0;
    for (const Entry& e : entries) longest = std::max(longest, VisibleLength(e.label));
    right = 1 - page.fx(0.8 * h + sample_mm + 0.6 * h + longest * kCharWidth * h + 0.8 * h);
    double y = top - page.fy(2.0 * h);
    for (const Entry& e : entries) {
      const double x = right + page.fx(0.8 * h);
      out.samples.push_back({x, x + page.fx(sample_mm), y, e.style, e.marker, e.dash, e.width_pt});
      out.texts.push_back(Text(page, x + page.fx(sample_mm + 0.6 * h), y, 0, false, 1, e.label, "legend"));
      y -= page.fy(row_mm);
    }
  } else if (below) {
    bottom = page.fy(legend_mm);
    double y = bottom - page.fy(row_mm * 0.5 + 0.3 * h);
    for (const auto& row : legend_rows) {
      double x = page.fx(0.8 * h);
      for (const Entry* e : row) {
        out.samples.push_back({x, x + page.fx(sample_mm), y, e->style, e->marker, e->dash, e->width_pt});
        out.texts.push_back(Text(page, x + page.fx(sample_mm + 0.6 * h), y, 0, false, 1, e->label, "legend"));
        x += page.fx(sample_mm + 0.6 * h + VisibleLength(e->label) * kCharWidth * h + 1.6 * h);
      }
      y -= page.fy(row_mm);
    }
  }

  const int rows = std::max(fig.rows, 1), columns = std::max(fig.columns, 1);
  const double cell_w = right / columns, cell_h = (top - bottom) / rows;
  auto cell_of = [&](size_t i) {
    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    const double x0 = c * cell_w, y1 = top - r * cell_h;
    return Cell{x0, x0 + cell_w, y1 - cell_h, y1};
  };
  // aligned columns: each column's innermost edges over its panels, then every panel of the
  // column fitted between them (stacked time axes line up)
  std::vector<std::array<double, 2>> column_x(columns, {0.0, 1.0});
  if (fig.align_columns) {
    for (size_t i = 0; i < fig.panels.size(); ++i) {
      const PanelPlacement free = FitPanel(page, fig.panels[i], cell_of(i), nullptr);
      std::array<double, 2>& edges = column_x[i % columns];
      edges[0] = std::max(edges[0], free.x0), edges[1] = std::min(edges[1], free.x1);
    }
  }
  for (size_t i = 0; i < fig.panels.size(); ++i) {
    const Cell cell = cell_of(i);
    const PanelPlacement placed =
        FitPanel(page, fig.panels[i], cell, fig.align_columns ? column_x[i % columns].data() : nullptr);
    PlacePanelTexts(page, fig.panels[i], cell, placed, out.texts);
    out.panels.push_back(placed);
  }
  return out;
}

bool Overlap(const TextBox& a, const TextBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

std::vector<std::string> LayoutProblems(const PaperLayout& layout) {
  std::vector<std::string> problems;
  const auto& b = layout.boxes;
  for (size_t i = 0; i < b.size(); ++i) {
    if (b[i].x0 < 0 || b[i].y0 < 0 || b[i].x1 > 1 || b[i].y1 > 1) {
      problems.push_back(b[i].kind + " '" + b[i].text + "' leaves the page");
    }
    for (size_t j = i + 1; j < b.size(); ++j) {
      if (Overlap(b[i], b[j])) {
        problems.push_back(b[i].kind + " '" + b[i].text + "' overlaps " + b[j].kind + " '" + b[j].text + "'");
      }
    }
  }
  return problems;
}

}  // namespace xstiff
