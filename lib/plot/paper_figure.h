// A figure in the paper's layout, as plain data: a grid of panels, each with its series,
// axis labels (units included) and title, and one legend beside or below the panels.
// plot/paper_plot.h draws it with PLplot into SVG, PDF or PNG.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace xstiff {

constexpr double kNoRange = std::numeric_limits<double>::quiet_NaN();

// A line's look: its colour says what it is (the variant, the joint: plot/paper_plot.cc,
// kColours; style 0 is always "coupled", 1 "uncoupled", the same in every figure of the
// report). Every line has the same thin width. Dashes only where a curve is sparse (a
// function of time): a dense orbit drawn dashed turns into a hatched blob (issue 28).
constexpr int kCoupledStyle = 0, kUncoupledStyle = 1;
// The dash patterns a series can have (PaperSeries::dash 0 .. kPaperDashes-1; 0 solid).
constexpr int kPaperDashes = 4;

struct PaperSeries {
  std::vector<double> x, y;
  std::string label;   // legend entry; empty: not in the legend
  int style = 0;       // colour, 0 .. kPaperStyles-1
  bool marker = false; // a circle at the last point (where a motion ends)
  int dash = 0;        // 0 solid; 1.. a dash pattern (a sparse curve beside others)
  bool points = false; // a circle at every point (a few values: a sweep's grid points)
  double width_pt = 0; // 0: the one line width; wider: a band under the lines drawn after it
};

// A time interval to shade in every time panel (a push, a guided stretch, a hold), and in a
// phase plot nothing: a phase plot has no time axis.
struct PaperInterval {
  double t0, t1;       // s
  std::string label;   // legend entry, e.g. "push"
};

struct PaperPanel {
  std::string title;
  std::string short_title;       // used when `title` is wider than the panel (empty: title)
  std::string x_label, y_label;  // with units, e.g. "q#d2#u (rad)"
  std::vector<PaperSeries> series;
  bool equal_aspect = false;     // an end-effector path: the same scale on both axes
  bool y_magnitude = false;      // y is a distance (≥ 0): equal_aspect widens it upwards only
  bool time_axis = false;        // x is t (s): the figure's intervals are shaded
  std::vector<PaperInterval> intervals;  // shaded in this time panel only (a run's own hold)
  std::vector<double> y_bounds;  // horizontal lines drawn across (a control's bounds)
  std::vector<std::string> x_categories;  // x is the position 1..n of these names (a sweep's
                                          // push directions): ticks at each, labelled by name
  bool y_log = false;            // y holds log10 of the values: ticks at powers of ten
  bool x_log = false;            // x holds log10 of the values: ticks at powers of ten
  // the data range to show, NaN: the series' own (panels side by side share theirs)
  double x_min = kNoRange, x_max = kNoRange, y_min = kNoRange, y_max = kNoRange;
};

// A panel with its axis labels (units included) and nothing else yet.
inline PaperPanel AxesPanel(std::string x_label, std::string y_label, bool equal_aspect = false) {
  PaperPanel p;
  p.x_label = std::move(x_label);
  p.y_label = std::move(y_label);
  p.equal_aspect = equal_aspect;
  return p;
}

enum class LegendPlace { kRight, kBelow };

// Printed widths (reference: IEEE): one column 3.5 in, the text width 7.16 in.
constexpr double kColumnWidthPt = 252, kTextWidthPt = 515.52;
// Text size once printed at that width (journals ask 7-9 pt; IEEE 8 pt).
constexpr double kPaperFontPt = 8;

struct PaperFigure {
  std::string title;                // not drawn in the paper figures: a caption belongs beside
  std::string caption;              // the figure's caption, written beside it (<stem>.caption.txt)
  int rows = 1, columns = 1;        // panels fill the grid row by row
  std::vector<PaperPanel> panels;
  std::vector<PaperInterval> intervals;  // shaded in every time panel
  LegendPlace legend = LegendPlace::kRight;
  double width_pt = kColumnWidthPt, height_pt = 0;  // page size; height 0: from the rows
  double row_height_pt = 0;         // with height 0: a row's height (0: from the panels' width)
  // the panels of a column share their left and right edges, the widest labels' margins:
  // stacked time panels then show one instant at one x
  bool align_columns = false;
};

enum class FigureFormat { kSvg, kPdf, kPng };

// One text item placed on the page, in page fractions (0..1 from the bottom left), estimated
// from the character height and the number of characters: what a test checks for overlap.
struct TextBox {
  double x0, y0, x1, y1;
  std::string text;
  std::string kind;  // "xtick", "ytick", "xlabel", "ylabel", "title", "legend"
};

struct PaperLayout {
  std::vector<TextBox> boxes;
};

// Whether two boxes share area (touching edges do not count).
bool Overlap(const TextBox& a, const TextBox& b);

// Every pair of overlapping boxes, and every box not inside [0, 1]², as readable lines.
std::vector<std::string> LayoutProblems(const PaperLayout& layout);

}  // namespace xstiff
