#include "figures/comparison_plots.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "figures/paper_figures.h"
#include "figures/paper_words.h"

namespace xstiff {
namespace {

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string MetricUnit(const std::string& metric) {
  // what the name says it measures (docs/metrics.md); ratios, fits and counts have none
  if (StartsWith(metric, "omega")) return "rad/s";
  if (StartsWith(metric, "ee_speed") && metric != "ee_speed_ratio") return "m/s";
  if (StartsWith(metric, "replay_speed")) return "m/s";
  if (StartsWith(metric, "replay_q_error") || StartsWith(metric, "release_angle") || StartsWith(metric, "angle")) return "rad";
  if (StartsWith(metric, "E_") || (StartsWith(metric, "energy_") && metric != "energy_drift")) return "J";
  return "—";
}

std::vector<std::string> AlikeSeries(const PaperPanel& panel) {
  std::vector<std::string> alike;
  std::map<std::pair<int, int>, std::string> first;  // (colour, dash) → the series drawn so
  for (const PaperSeries& s : panel.series) {
    const auto [it, added] = first.emplace(std::make_pair(s.style, s.dash), s.label);
    if (!added) alike.push_back("'" + s.label + "' looks like '" + it->second + "'");
  }
  return alike;
}

bool SpansDecades(const std::vector<double>& values) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    if (v <= 0) return false;
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  return lo <= hi && hi / lo > 100;
}

PaperFigure PhaseCompareFigure(const std::vector<PhaseRun>& runs, const std::vector<std::string>& joints,
                               const std::vector<int>& qposadr, const std::vector<int>& dofadr, size_t left_out) {
  PaperFigure fig;
  fig.width_pt = kTextWidthPt;  // the report's, not a journal's: room for a panel per joint
  fig.columns = std::min<int>(3, std::max<size_t>(1, joints.size()));
  fig.rows = (static_cast<int>(joints.size()) + fig.columns - 1) / fig.columns;
  fig.legend = LegendPlace::kBelow;
  std::vector<const Scenario*> scenarios;
  for (const PhaseRun& r : runs) scenarios.push_back(r.scenario);
  const std::vector<int> styles = VariantStyles(scenarios);
  for (size_t j = 0; j < joints.size(); ++j) {
    PaperPanel p = AxesPanel("q (rad)", "q̇ (rad/s)");
    p.title = JointWords(joints[j]);
    for (size_t v = 0; v < runs.size(); ++v) {
      const StateTrajectory& t = *runs[v].traj;
      PaperSeries s;
      for (size_t k = 0; k < t.Size(); ++k) {
        s.x.push_back(t.Qpos(k)[qposadr[j]]);
        s.y.push_back(t.Qvel(k)[dofadr[j]]);
      }
      // words; two runs the words do not tell apart (with and without Coriolis) also by name
      s.label = VariantWords(*runs[v].scenario, joints.size());
      int same = 0;
      for (const PhaseRun& r : runs) same += VariantWords(*r.scenario, joints.size()) == s.label;
      if (same > 1) s.label += " (" + runs[v].scenario->variant + ")";
      s.style = styles[v];
      p.series.push_back(std::move(s));
    }
    fig.panels.push_back(std::move(p));
  }
  fig.caption = "Every variant's phase plot, q against q̇, a panel per joint.";
  if (left_out > 0) {  // solid orbits are told apart by colour alone: no more runs than colours
    fig.caption = "The phase plots of " + std::to_string(runs.size()) + " of the " + std::to_string(runs.size() + left_out) +
                  " variants (one colour each; `report: variants:` chooses which), q against q̇, a panel per joint. "
                  "Each run's own phase_portrait.png shows the others.";
  }
  return fig;
}

PaperFigure SweepFigure(const ScenarioFile& file, const SweepTable& t, size_t x_axis) {
  const SweepAxis& xa = file.sweep[x_axis];
  bool categorical = false;
  for (double v : xa.values) categorical = categorical || std::isnan(v);
  std::vector<double> all;
  for (const auto& row : t.values) all.insert(all.end(), row.begin(), row.end());
  const bool log = SpansDecades(all);

  PaperFigure fig;
  fig.width_pt = kColumnWidthPt;
  fig.row_height_pt = 170;
  fig.legend = LegendPlace::kBelow;
  const std::string unit = MetricUnit(t.metric);
  PaperPanel p = AxesPanel(xa.name + (categorical ? "" : " (as given)"), t.metric + " (" + unit + ")");
  p.y_log = log;
  if (log) p.y_label = t.metric + (unit == "—" ? " (log scale)" : " (" + unit + ", log scale)");
  if (categorical) p.x_categories = xa.labels;
  p.title = t.metric + " over the sweep";

  std::vector<std::string> names;
  std::map<std::string, size_t> index;  // line name → position in p.series
  for (size_t col = 0; col < t.variants.size(); ++col) {
    const Scenario* base = PaperVariant(file, t.variants[col]);
    for (size_t row = 0; row < t.points.size(); ++row) {
      const double y = t.values[row][col];
      if (std::isnan(y)) continue;
      // the law in words; the variant's name too where the words do not start with it
      std::string name = t.variants[col];
      if (base) {
        const std::string words = VariantWords(*base);
        name = words.rfind(t.variants[col] + ",", 0) == 0 ? words : t.variants[col] + " (" + words + ")";
      }
      double x = 0;
      for (size_t a = 0; a < t.points[row].size(); ++a) {
        const SweepCoordinate& c = t.points[row][a];
        if (a == x_axis) {
          x = std::isnan(c.value) ? static_cast<double>(std::find(xa.labels.begin(), xa.labels.end(), c.label) - xa.labels.begin() + 1)
                                  : c.value;
        } else {
          name += ", " + c.axis + " = " + c.label;
        }
      }
      const auto [it, added] = index.emplace(name, p.series.size());
      if (added) {
        PaperSeries s;
        s.label = name;
        s.points = true;
        p.series.push_back(std::move(s));
        names.push_back(t.variants[col]);
      }
      p.series[it->second].x.push_back(x);
      p.series[it->second].y.push_back(log ? std::log10(y) : y);
    }
  }
  // colours by law, as everywhere in the report (one per variant as written); a variant's
  // several lines (other axes' values) its colour, one dash each
  std::vector<std::string> distinct;
  for (const std::string& n : names) {
    if (std::find(distinct.begin(), distinct.end(), n) == distinct.end()) distinct.push_back(n);
  }
  std::vector<const Scenario*> scenarios;
  for (const std::string& n : distinct) scenarios.push_back(PaperVariant(file, n));
  const std::vector<int> styles = VariantStyles(scenarios);
  std::map<int, int> dashes_of;
  for (size_t i = 0; i < p.series.size(); ++i) {
    const int style = styles[std::find(distinct.begin(), distinct.end(), names[i]) - distinct.begin()];
    p.series[i].style = style;
    p.series[i].dash = dashes_of[style]++ % kPaperDashes;
  }
  fig.panels.push_back(std::move(p));
  return fig;
}

}  // namespace xstiff
