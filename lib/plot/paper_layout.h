// Where everything of a PaperFigure goes on the page, decided before anything is drawn:
// panel viewports, tick values and labels, text positions and the legend. Page fractions
// throughout (0..1 from the bottom left); text sizes from one character height.
//
// Text extents are estimated, not measured: PLplot's character height h is the height of a
// digit, a digit is 0.81 h wide in the cairo drivers' sans font (measured on a PNG), and a
// line of text with descenders spans ±0.7 h around its centre. Labels use 0.85 h a character.
#pragma once

#include <string>
#include <vector>

#include "plot/paper_figure.h"
#include "plot/nice_ticks.h"

namespace xstiff {

struct PlacedText {
  double x, y;          // reference point: vertical centre, at fraction `just` along the text
  double just = 0.5;    // 0 left, 0.5 centre, 1 right
  bool vertical = false;  // reading upwards (y-axis labels)
  double scale = 1;     // of the character height
  std::string text;
  TextBox box;
};

struct PanelPlacement {
  double x0, x1, y0, y1;  // viewport
  TickAxis x, y;
};

struct LegendSample {
  double x0, x1, y;  // line sample
  int style;
  bool marker;
  int dash = 0;
  double width_pt = 0;
};

struct FigurePlacement {
  double width_pt, height_pt;
  double char_mm;   // character height h in mm (at 72 points per inch)
  double font_pt;   // the font size that character height gives (kPaperFontPt)
  std::vector<PanelPlacement> panels;
  std::vector<PlacedText> texts;
  std::vector<LegendSample> samples;
};

// PLplot's character height h (plschr, mm) is the height of a digit; the cairo drivers draw
// a font of h mm at 96 dpi, i.e. 96/25.4 · h points (measured: a 2.0779 mm h gave the PDF's
// text matrix 7.8525 pt, ratio 3.779).
constexpr double kFontPtPerCharMm = 96 / 25.4;
// Character height of every paper figure: the one that prints kPaperFontPt (8 pt) text.
constexpr double kPaperCharMm = kPaperFontPt / kFontPtPerCharMm;

FigurePlacement PlaceFigure(const PaperFigure& fig);

// Characters as they show: PLplot escapes (#u, #d) removed, UTF-8 sequences counted once.
double VisibleLength(const std::string& text);

}  // namespace xstiff
