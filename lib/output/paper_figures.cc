#include "output/paper_figures.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "record/atomic_file.h"
#include "render/paper_plot.h"
#include "render/recording_trajectory.h"

namespace xstiff {

namespace fs = std::filesystem;

std::optional<PaperFigureSpec> PaperFigureFor(const ScenarioFile& file) {
  if (file.report.paper_figures.empty()) return std::nullopt;
  // one figure a file (the loader takes a list, for the day a file shows two)
  const PaperFigureDecl& d = file.report.paper_figures.front();
  const std::pair<const char*, PaperKind> kinds[] = {{"phase_plots", PaperKind::kPhasePlots},
                                                     {"joint_phases", PaperKind::kJointPhases},
                                                     {"energy_transfer", PaperKind::kEnergyTransfer},
                                                     {"throw", PaperKind::kThrow},
                                                     {"slingshot", PaperKind::kSlingshot},
                                                     {"variable_stiffness", PaperKind::kVariableStiffness}};
  PaperKind kind = PaperKind::kPhasePlots;
  for (const auto& [name, k] : kinds) kind = d.layout == name ? k : kind;
  return PaperFigureSpec{d.paper, d.file, kind, d.variants, d.parts};
}

std::vector<const Scenario*> PaperFigureRuns(const PaperFigureSpec& spec, const ScenarioFile& file) {
  std::vector<const Scenario*> runs;
  for (const Scenario& s : file.variants) {
    const std::string& base = file.sweep.empty() ? s.variant : s.base_variant;
    if (std::find(spec.variants.begin(), spec.variants.end(), base) != spec.variants.end()) runs.push_back(&s);
  }
  return runs;
}

double PaperWidthPt(const ScenarioFile& file) {
  return file.report.figure_width == FigureWidth::kText ? kTextWidthPt : kColumnWidthPt;
}

const Scenario* PaperVariant(const ScenarioFile& file, const std::string& name) {
  for (const Scenario& s : file.variants) {
    if ((file.sweep.empty() ? s.variant : s.base_variant) == name) return &s;
  }
  return nullptr;
}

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
    // the layout is checked on synthetic recordings by tests/unit/output/paper_figures_test.cc; a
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
