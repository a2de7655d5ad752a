#include "output/paper_figure_files.h"

#include <filesystem>

#include "figures/paper_figures.h"
#include "plot/paper_plot.h"
#include "record/atomic_file.h"
#include "render/recording_trajectory.h"

namespace xstiff {

namespace fs = std::filesystem;

std::vector<std::string> WritePaperFigures(const OutputLayout& out, const ScenarioFile& file,
                                           std::vector<std::string>* notes) {
  const std::optional<PaperFigureSpec> spec = PaperFigureFor(file);
  if (!spec) return {};
  // a variant the figure shows that this invocation did not run (`run --variant`): no figure,
  // rather than one with an empty panel
  for (const std::string& v : spec->variants) {
    if (!PaperVariant(file, v)) return {};
  }
  RecordingsByRun runs;
  for (const Scenario* s : PaperFigureRuns(*spec, file)) {
    const VariantFolder folder = out.VariantDir(*s);
    bool found = false;
    for (const bool diverged : {false, true}) {
      const std::string csv = folder.Timeseries(diverged);
      if (found || !fs::exists(csv)) continue;
      runs.emplace(s->variant, ReadRecordingCsv(csv));
      found = true;
    }
    if (!found) return {};  // another shard's run, or a failed one: no figure with a hole in it
  }
  if (runs.empty()) return {};
  const ScenarioFolder folder = out.ScenarioDir(file.name);
  std::vector<std::string> written;
  for (size_t part = 0; part <= spec->parts.size(); ++part) {
    const std::string& stem = part == 0 ? spec->stem : spec->parts[part - 1];
    const PaperFigure figure = BuildPaperFigure(*spec, file, runs, static_cast<int>(part));
    // the layout is checked on synthetic recordings by tests/unit/figures/paper_figures_test.cc; a
    // real one that still crowds its labels is reported, not hidden
    for (const std::string& problem : LayoutProblems(LayOutPaperFigure(figure))) {
      if (notes) notes->push_back("note: " + folder.PaperFigure(stem, "svg") + ": " + problem);
    }
    for (const auto& [extension, format] : {std::pair{"svg", FigureFormat::kSvg}, std::pair{"pdf", FigureFormat::kPdf},
                                            std::pair{"png", FigureFormat::kPng}}) {
      written.push_back(folder.PaperFigure(stem, extension));
      WritePaperFigure(written.back(), figure, format);
    }
    // the caption belongs beside the figure, not in it (the manuscript's, and report.md's)
    written.push_back(folder.PaperFigure(stem, "caption.txt"));
    WriteFileAtomic(written.back(), figure.caption + "\n");
  }
  return written;
}

}  // namespace xstiff
