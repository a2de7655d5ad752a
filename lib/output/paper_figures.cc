#include "output/paper_figures.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "record/atomic_file.h"
#include "render/paper_plot.h"
#include "render/recording_trajectory.h"

namespace xstiff {

namespace fs = std::filesystem;

const std::vector<PaperFigureSpec>& PaperFigureSpecs() {
  static const std::vector<PaperFigureSpec> specs = {
      {"fig02_free_oscillation", "fig02", PaperKind::kPhasePlots, {"coupled", "uncoupled"}, {}},
      {"fig02_gravity", "fig02", PaperKind::kPhasePlots, {"coupled_fixed", "gravity_aware", "uncoupled", "coupled_fixed_small", "gravity_aware_small", "uncoupled_small"}, {}},
      {"fig03_04_push", "fig03_04", PaperKind::kJointPhases, {"coupled", "uncoupled"}, {"fig03", "fig04"}},
      {"fig05_06_ellipse", "fig05_06", PaperKind::kJointPhases, {"coupled", "uncoupled"}, {"fig05", "fig06"}},
      {"fig07_08_energy_transfer", "fig07_08", PaperKind::kEnergyTransfer, {"coupled", "uncoupled"}, {}},
      {"fig10_11_double_pendulum_throw", "fig10_11", PaperKind::kThrow, {"coupled", "uncoupled"}, {}},
      {"fig12_13_shoulder_throw", "fig12_13", PaperKind::kThrow, {"coupled", "uncoupled"}, {}},
      {"slingshot", "slingshot", PaperKind::kSlingshot, {"coupled", "uncoupled", "twin_diagonal"}, {}},
  };
  return specs;
}

const PaperFigureSpec* PaperFigureFor(const ScenarioFile& file) {
  for (const PaperFigureSpec& spec : PaperFigureSpecs()) {
    if (spec.scenario == file.name) return &spec;
  }
  return nullptr;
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
  const PaperFigureSpec* spec = PaperFigureFor(file);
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
