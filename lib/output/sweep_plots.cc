#include "output/sweep_plots.h"

#include <algorithm>
#include <cmath>

#include "figures/comparison_plots.h"
#include "output/loop_sweep_plot.h"
#include "figures/sweep_table.h"
#include "plot/paper_plot.h"

namespace xstiff {
namespace {

// The axis plotted along x: the first whose values are all numbers, else the first (its
// values are then categories, named on the axis).
size_t XAxis(const ScenarioFile& file) {
  for (size_t a = 0; a < file.sweep.size(); ++a) {
    bool numeric = true;
    for (double v : file.sweep[a].values) numeric = numeric && !std::isnan(v);
    if (numeric) return a;
  }
  return 0;
}

}  // namespace

std::vector<std::string> WriteSweepPlots(const ScenarioFolder& folder, const ScenarioFile& file,
                                         const std::vector<VariantOutcome>& outcomes) {
  std::vector<std::string> notes;
  WriteLoopSweepPlot(folder, file, outcomes);  // a throw's K_P sweep through its motor loop, if any
  if (file.sweep.empty()) return notes;
  const size_t x_axis = XAxis(file);
  for (const std::string& metric : SweepMetrics(file, outcomes)) {
    const PaperFigure fig = SweepFigure(file, MakeSweepTable(file, outcomes, metric), x_axis);
    const size_t lines = fig.panels.front().series.size();
    if (lines == 0) continue;
    // colours by law and a dash per line of one law: a line beyond those looks like another
    const std::vector<std::string> alike = AlikeSeries(fig.panels.front());
    if (!alike.empty()) {
      notes.push_back(file.name + ": sweep plot of " + metric + " not drawn: of its " + std::to_string(lines) +
                      " lines, " + alike.front() + " (" + std::to_string(alike.size()) +
                      " such; the numbers are in comparison.md)");
      continue;
    }
    WritePaperFigure(folder.SweepPlot(metric), fig, FigureFormat::kPng);
  }
  return notes;
}

}  // namespace xstiff
