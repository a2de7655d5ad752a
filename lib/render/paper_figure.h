// A figure in the paper's layout, as plain data: a grid of panels, each with its series,
// axis labels (units included) and title, and one legend beside or below the panels.
// render/paper_plot.h draws it with PLplot into SVG, PDF or PNG.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace xstiff {

constexpr double kNoRange = std::numeric_limits<double>::quiet_NaN();

// A line's look, told apart in colour *and* in greyscale: style k has its own colour of its
// own lightness, its own dash pattern and its own width (render/paper_plot.cc, kStyles).
struct PaperSeries {
  std::vector<double> x, y;
  std::string label;   // legend entry; empty: not in the legend
  int style = 0;       // 0 .. kPaperStyles-1
  bool marker = false; // a circle at the last point (where a motion ends)
};

struct PaperPanel {
  std::string title;
  std::string x_label, y_label;  // with units, e.g. "q#d2#u (rad)"
  std::vector<PaperSeries> series;
  bool equal_aspect = false;     // an end-effector path: the same scale on both axes
  bool y_magnitude = false;      // y is a distance (≥ 0): equal_aspect widens it upwards only
  // the data range to show, NaN: the series' own (panels side by side share theirs)
  double x_min = kNoRange, x_max = kNoRange, y_min = kNoRange, y_max = kNoRange;
};

enum class LegendPlace { kRight, kBelow };

struct PaperFigure {
  std::string title;
  int rows = 1, columns = 1;        // panels fill the grid row by row
  std::vector<PaperPanel> panels;
  LegendPlace legend = LegendPlace::kRight;
  double width_pt = 720, height_pt = 0;  // page size; height 0: 250 pt per row plus the title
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
