// Variable stiffness (issue 30, scenarios/vsa_fig*_four_way.yaml) in one figure: a row per VSA
// design, and in its columns the stiffness s(t) with its bounds (λ for the coupled design, k
// for the uncoupled ones), the motor control u = θ̇ with ±θ̇_max, the link velocities q̇ and
// the end effector's speed, with the fixed spring of the same side (coupled or uncoupled)
// beside it in grey, so the gain over a fixed spring is read off the last column.
#include <cmath>

#include "figures/paper_figures.h"
#include "figures/paper_words.h"

namespace xstiff {
namespace {

using Series = std::vector<double>;


std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

// "coupled VSA, λ ∈ [25, 100], |λ̇| ≤ 1000": what a row is, in the scenario's own numbers
std::string DesignWords(const Scenario& s) {
  const OcpVsaSpec& v = *s.optimal_control()->vsa;
  const bool coupled = v.kind == VsaKind::kCoupled;
  const std::string sym = coupled ? "λ" : "k";
  const std::string what = coupled ? "coupled VSA, K = λ(t)·M(q0)"
                           : v.kind == VsaKind::kUncoupledCommon ? "uncoupled VSA, K = k(t)·I"
                                                                  : "uncoupled VSA, K = diag(k_i(t))";
  return what + ", " + sym + " ∈ [" + Number(v.min) + ", " + Number(v.max) + "], |" + sym + "̇| ≤ " + Number(v.w_max);
}

PaperPanel TimePanel(const std::string& y_label, const std::string& title, const std::string& short_title) {
  PaperPanel p = AxesPanel("t (s)", y_label);
  p.time_axis = true;
  p.title = title;
  p.short_title = short_title;
  return p;
}

void Add(PaperPanel& p, const Recording* r, const std::string& column, const std::string& label, int style, int dash) {
  Series y = RecordedColumn(r, column);
  if (y.empty()) return;
  p.series.push_back({RecordedColumn(r, "time"), std::move(y), label, style, false, dash});
}

// Panels in column c share their y range, so the designs compare by eye down a column (the
// stiffness column not: its units differ between λ and k; q̇ not: a fast design's final
// 100 rad/s would flatten the slow ones').
void ShareColumn(PaperFigure& fig, int c) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = c; i < fig.panels.size(); i += fig.columns) {
    for (const PaperSeries& s : fig.panels[i].series) {
      for (double v : s.y) if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    for (double b : fig.panels[i].y_bounds) lo = std::min(lo, b), hi = std::max(hi, b);
  }
  if (!(lo <= hi)) return;
  for (size_t i = c; i < fig.panels.size(); i += fig.columns) fig.panels[i].y_min = lo, fig.panels[i].y_max = hi;
}

}  // namespace

PaperFigure VariableStiffnessFigure(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  std::vector<const Scenario*> designs, fixed;
  for (const std::string& v : spec.variants) {
    const Scenario* s = PaperVariant(file, v);
    if (!s || !s->optimal_control()) continue;
    (s->optimal_control()->vsa ? designs : fixed).push_back(s);
  }
  const int columns = 4;
  PaperFigure fig;
  fig.rows = static_cast<int>(designs.size());
  fig.columns = columns;
  fig.width_pt = PaperWidthPt(file);
  fig.legend = LegendPlace::kBelow;
  std::string rows_words;
  bool coupled_named = false, uncoupled_named = false, fixed_named = false;
  for (size_t d = 0; d < designs.size(); ++d) {
    const Scenario& s = *designs[d];
    const OcpVsaSpec& v = *s.optimal_control()->vsa;
    const bool coupled = v.kind == VsaKind::kCoupled;
    const auto found = runs.find(s.variant);
    const Recording* r = found == runs.end() ? nullptr : &found->second;
    // the coupled and the uncoupled design keep their colours in every row (one mapping
    // across the report: figures/paper_words.h)
    const int style = CoupledLaw(s.stiffness) ? kCoupledStyle : kUncoupledStyle;
    const std::string row = "(" + std::string(1, static_cast<char>('a' + d)) + ") ";
    rows_words += (d ? "; " : "") + row + DesignWords(s);
    const std::string sym = coupled ? "λ" : "k";
    const std::string side = VariantShortWords(s) + " VSA, |" + sym + "̇| ≤ " + Number(v.w_max);

    PaperPanel stiffness = TimePanel(coupled ? "λ (1/s²)" : "k (N·m/rad)", row + side + ": " + sym + "(t)", row + sym + "(t)");
    stiffness.y_bounds = {v.min, v.max};
    stiffness.y_min = v.min, stiffness.y_max = v.max;  // the whole range the design may use
    // every s_j the replay recorded (one for coupled and uncoupled_common, n for uncoupled_each)
    for (int j = 0; r && r->Find("vsa:s" + std::to_string(j)) >= 0; ++j) Add(stiffness, r, "vsa:s" + std::to_string(j), "", style, j);
    fig.panels.push_back(std::move(stiffness));

    PaperPanel u = TimePanel("u (rad/s)", row + "control u", row + "u");
    PaperPanel qd = TimePanel("q̇ (rad/s)", row + "link q̇", row + "q̇");
    u.y_bounds = {-s.optimal_control()->theta_dot_max, s.optimal_control()->theta_dot_max};
    const std::vector<std::string> joints = FigureJoints(file, runs);
    for (size_t j = 0; j < joints.size(); ++j) {
      // joints by dash, as in the throw figure: colour stays the design's side
      const std::string label = d == 0 ? JointWords(joints[j]) : "";
      Add(u, r, "u:" + joints[j], label, style, static_cast<int>(j));
      Add(qd, r, "qd:" + joints[j], "", style, static_cast<int>(j));
    }
    fig.panels.push_back(std::move(u));
    fig.panels.push_back(std::move(qd));

    PaperPanel speed = TimePanel("v_EE (m/s)", row + "EE speed", row + "v_EE");
    bool& named = CoupledLaw(s.stiffness) ? coupled_named : uncoupled_named;
    Add(speed, r, "ee:speed", named ? "" : VariantShortWords(s) + " VSA", style, 0);
    named = true;
    for (size_t f = 0; f < fixed.size(); ++f) {
      if (CoupledLaw(fixed[f]->stiffness) != CoupledLaw(s.stiffness)) continue;
      const auto ff = runs.find(fixed[f]->variant);
      if (ff == runs.end()) continue;
      // grey (plot/paper_plot.cc kColours 6), dashed: the fixed spring the design varies
      Add(speed, &ff->second, "ee:speed", fixed_named ? "" : "fixed spring, same side", 6, 1);
      fixed_named = true;
    }
    fig.panels.push_back(std::move(speed));
  }
  ShareColumn(fig, 1);  // u: ±θ̇_max in every row
  ShareColumn(fig, 3);  // v_EE
  std::string fixed_words;
  for (size_t f = 0; f < fixed.size(); ++f) fixed_words += (f ? "; " : "") + VariantWords(*fixed[f], fixed[f]->joints.size());
  fig.caption = (spec.paper.empty() ? std::string("Figure") : "Fig. " + std::to_string(spec.paper.front())) + ". " +
                (file.report.title.empty() ? file.name : file.report.title) +
                ", over time: the stiffness s(t) (λ, or k) with its bounds (dashed grey), the control u = θ̇ with ±θ̇_max, "
                "the link velocities q̇ (joint 1 solid, joint 2 dashed, and so on) and the end effector's speed v_EE, "
                "beside the fixed spring of the same side (grey, dashed: " +
                fixed_words + "). Rows: " + rows_words + ".";
  return fig;
}

}  // namespace xstiff
