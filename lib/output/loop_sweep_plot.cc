#include "output/loop_sweep_plot.h"

#include <filesystem>
#include <string>

#include "figures/loop_sweep_figure.h"
#include "plot/paper_plot.h"
#include "render/recording_trajectory.h"

namespace xstiff {

namespace fs = std::filesystem;

void WriteLoopSweepPlot(const ScenarioFolder& folder, const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes) {
  std::vector<LoopSweepRun> runs;
  for (const VariantOutcome& o : outcomes) {
    const std::string path = (fs::path(folder.dir()) / o.scenario.variant / "loop_sweep.csv").string();
    if (!o.scenario.motors || o.scenario.motors->loop_sweep.empty() || !fs::is_regular_file(path)) continue;
    runs.push_back({&o.scenario, ReadRecordingCsv(path)});
  }
  if (runs.empty()) return;
  const PaperFigure fig = LoopSweepFigure(file, runs);
  for (const auto& [extension, format] : {std::pair{"png", FigureFormat::kPng}, {"svg", FigureFormat::kSvg}, {"pdf", FigureFormat::kPdf}}) {
    WritePaperFigure((fs::path(folder.dir()) / (std::string("loop_sweep.") + extension)).string(), fig, format);
  }
}

}  // namespace xstiff
