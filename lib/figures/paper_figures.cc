#include "figures/paper_figures.h"

#include <algorithm>

namespace xstiff {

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

std::vector<double> RecordedColumn(const Recording* r, const std::string& name) {
  if (!r) return {};
  const int c = r->Find(name);
  if (c < 0) return {};
  std::vector<double> v(r->rows());
  for (size_t k = 0; k < v.size(); ++k) v[k] = r->at(k, c);
  return v;
}

namespace {

// Every joint recorded as q:<name>, in column order.
std::vector<std::string> RecordedJoints(const Recording& run) {
  std::vector<std::string> joints;
  for (const std::string& c : run.columns()) {
    if (c.rfind("q:", 0) == 0) joints.push_back(c.substr(2));
  }
  return joints;
}

}  // namespace

std::vector<std::string> FigureJoints(const ScenarioFile& file, const std::map<std::string, Recording>& runs) {
  if (!file.variants.empty() && !file.variants.front().joints.empty()) return file.variants.front().joints;
  if (runs.empty()) return {};
  return RecordedJoints(runs.begin()->second);
}

std::vector<std::string> FigureJoints(const Scenario& s, const Recording& run) {
  return s.joints.empty() ? RecordedJoints(run) : s.joints;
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

}  // namespace xstiff
