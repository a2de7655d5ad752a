// The paper-layout figures' files (docs/figures.md): each figure the scenario declares
// (figures/paper_figures.h composes them) beside the scenario's outputs as
// DIR/<scenario>/<stem>.svg, .pdf and .png with <stem>.caption.txt, e.g.
// fig03_04_push/fig03_04.svg. Drawn after all runs from the variants' CSVs read back, so the
// bytes are the same whatever the thread, process or shard split (plot/paper_plot.h).
#pragma once

#include <string>
#include <vector>

#include "output/output_layout.h"
#include "scenario/scenario.h"

namespace xstiff {

// Writes the file's figures (spec.stem and each of spec.parts) in all three formats, with
// the caption beside each (<stem>.caption.txt), when it has one, every variant the figure
// shows is in `file` (`run --variant` may leave one out) and all their runs' CSVs are in
// `out`; returns the paths written (empty: none).
// `notes`: where a figure whose labels still crowd is reported, for the console
std::vector<std::string> WritePaperFigures(const OutputLayout& out, const ScenarioFile& file,
                                           std::vector<std::string>* notes = nullptr);

}  // namespace xstiff
