#include "output/sweep_plots.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "render/plot.h"
#include "render/png_io.h"
#include "output/run_renders.h"
#include "render/still_figures.h"
#include "output/sweep_table.h"

namespace xstiff {
namespace {

// The axis plotted along x: the first whose values are all numbers, else the first (its
// values then stand at 1, 2, ... in file order).
size_t XAxis(const ScenarioFile& file) {
  for (size_t a = 0; a < file.sweep.size(); ++a) {
    bool numeric = true;
    for (double v : file.sweep[a].values) numeric = numeric && !std::isnan(v);
    if (numeric) return a;
  }
  return 0;
}

std::vector<XYLine> Lines(const SweepTable& t, size_t x_axis, const SweepAxis& xa) {
  std::vector<XYLine> lines;
  std::map<std::string, size_t> index;  // line name → position in lines
  for (size_t col = 0; col < t.variants.size(); ++col) {
    for (size_t row = 0; row < t.points.size(); ++row) {
      const double y = t.values[row][col];
      if (std::isnan(y)) continue;
      std::string name = t.variants[col];
      double x = 0;
      for (size_t a = 0; a < t.points[row].size(); ++a) {
        const SweepCoordinate& c = t.points[row][a];
        if (a == x_axis) {
          // a non-numeric axis: its values stand at 1, 2, ... in file order
          x = std::isnan(c.value) ? static_cast<double>(std::find(xa.labels.begin(), xa.labels.end(), c.label) - xa.labels.begin() + 1)
                                  : c.value;
        } else {
          name += ", " + c.axis + "=" + c.label;
        }
      }
      const auto [it, added] = index.emplace(name, lines.size());
      if (added) lines.push_back({name, {}, {}});
      lines[it->second].x.push_back(x);
      lines[it->second].y.push_back(y);
    }
  }
  return lines;
}

}  // namespace

std::vector<std::string> WriteSweepPlots(const ScenarioFolder& folder, const ScenarioFile& file,
                                         const std::vector<VariantOutcome>& outcomes) {
  std::vector<std::string> notes;
  if (file.sweep.empty()) return notes;
  const size_t x_axis = XAxis(file);
  FigureRenderer figures(kFigureWidth, kFigureHeight);
  for (const std::string& metric : SweepMetrics(file, outcomes)) {
    const std::vector<XYLine> lines = Lines(MakeSweepTable(file, outcomes, metric), x_axis, file.sweep[x_axis]);
    if (lines.empty()) continue;
    if (static_cast<int>(lines.size()) > kPaletteSize) {
      notes.push_back(file.name + ": sweep plot of " + metric + " not drawn: " + std::to_string(lines.size()) +
                      " lines exceed the " + std::to_string(kPaletteSize) + " colours (the numbers are in comparison.md)");
      continue;
    }
    const Image image = figures.LinePlot(metric + " over the sweep", file.sweep[x_axis].name, lines);
    WritePng(folder.SweepPlot(metric), image, PngOptions::Figures());
  }
  return notes;
}

}  // namespace xstiff
