// Draws a PaperFigure (plot/paper_figure.h) with PLplot's cairo drivers into SVG, PDF or
// PNG. All PLplot calls of xstiff are in paper_plot.cc; PLplot keeps global state and is not
// thread-safe, so every figure is drawn under one process-wide mutex.
//
// Deterministic: the same figure gives the same bytes. Cairo 1.16 stamps a PDF with the
// time it was written (/CreationDate), and its SVG names surfaces by a process-wide counter;
// WritePaperFigure rewrites both (the date to a fixed one of the same length, in place).
#pragma once

#include <string>

#include "plot/paper_figure.h"

namespace xstiff {

constexpr int kPaperStyles = 9;

// Writes `fig` to `path` and returns where its text went. Throws RunError when PLplot or
// the file fails.
PaperLayout WritePaperFigure(const std::string& path, const PaperFigure& fig, FigureFormat format);

// The layout alone (no file): the same boxes WritePaperFigure places.
PaperLayout LayOutPaperFigure(const PaperFigure& fig);

// `svg` with cairo's process-wide surface numbers ("surface201") renumbered from 1 in order
// of appearance, so the bytes do not depend on what the process drew before.
std::string FixSvgSurfaceIds(const std::string& svg);

// `pdf` with every "/CreationDate (D:…)" and "/ModDate (D:…)" value replaced by a fixed date
// of the same length (so the cross-reference offsets stay right).
std::string FixPdfDates(std::string pdf);

}  // namespace xstiff
