// The paper-layout figures, one builder per kind (figures/paper_figures.h). Variants sit side
// by side in columns on shared axes; rows are what the paper's figure shows. Words, not ids
// (figures/paper_words.h): the legend names each variant by its law, the panels say which
// joint; the caption, written beside the figure, says what the rows and the shading are.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "figures/paper_figures.h"
#include "figures/paper_words.h"

namespace xstiff {
namespace {

using Series = std::vector<double>;


Series Scaled(Series v, double factor, double offset = 0) {
  for (double& x : v) x = factor * (x - offset);
  return v;
}

const Recording* Find(const RecordingsByRun& runs, const std::string& run) {
  auto it = runs.find(run);
  return it == runs.end() ? nullptr : &it->second;
}

// What the figure says about each variant it shows: the legend's words, the short panel
// title and the colour, the same for a variant in every figure of the report.
struct Side {
  std::string run, words, short_words;
  int style;
  std::string letter;  // "(a)": on its panels' titles, and in the caption that names its law
};

std::vector<Side> Sides(const PaperFigureSpec& spec, const ScenarioFile& file, size_t joints) {
  std::vector<const Scenario*> scenarios;
  for (const std::string& v : spec.variants) scenarios.push_back(PaperVariant(file, v));
  const std::vector<int> styles = VariantStyles(scenarios);
  std::vector<Side> sides;
  for (size_t i = 0; i < spec.variants.size(); ++i) {
    const Scenario* s = scenarios[i];
    sides.push_back({spec.variants[i], s ? VariantWords(*s, joints) : spec.variants[i], s ? VariantShortWords(*s) : spec.variants[i],
                     styles[i], "(" + std::string(1, static_cast<char>('a' + i)) + ")"});
  }
  return sides;
}

// Panels in the same column share their data ranges (fig02_gravity: a column is one swing,
// the large or the small one, and a small orbit on the large one's axes is a dot).
void ShareColumnRanges(PaperFigure& fig) {
  for (int c = 0; c < fig.columns; ++c) {
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (size_t i = c; i < fig.panels.size(); i += fig.columns) {
      for (const PaperSeries& s : fig.panels[i].series) {
        for (double v : s.x) if (std::isfinite(v)) xlo = std::min(xlo, v), xhi = std::max(xhi, v);
        for (double v : s.y) if (std::isfinite(v)) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
      }
    }
    if (!(xlo <= xhi && ylo <= yhi)) continue;
    for (size_t i = c; i < fig.panels.size(); i += fig.columns) {
      fig.panels[i].x_min = xlo, fig.panels[i].x_max = xhi, fig.panels[i].y_min = ylo, fig.panels[i].y_max = yhi;
    }
  }
}

// Panels in the same row share their data ranges, so coupled and uncoupled compare by eye.
void ShareRowRanges(PaperFigure& fig) {
  for (int r = 0; r < fig.rows; ++r) {
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (int c = 0; c < fig.columns; ++c) {
      const size_t i = r * fig.columns + c;
      if (i >= fig.panels.size()) break;
      for (const PaperSeries& s : fig.panels[i].series) {
        for (double v : s.x) if (std::isfinite(v)) xlo = std::min(xlo, v), xhi = std::max(xhi, v);
        for (double v : s.y) if (std::isfinite(v)) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
      }
      for (double b : fig.panels[i].y_bounds) ylo = std::min(ylo, b), yhi = std::max(yhi, b);
    }
    if (!(xlo <= xhi && ylo <= yhi)) continue;
    for (int c = 0; c < fig.columns; ++c) {
      const size_t i = r * fig.columns + c;
      if (i >= fig.panels.size()) break;
      fig.panels[i].x_min = xlo, fig.panels[i].x_max = xhi, fig.panels[i].y_min = ylo, fig.panels[i].y_max = yhi;
    }
  }
}

// "(a) coupled, K = 50·M(q0), joint 1": the long title names the law, the short one ("(a)
// coupled, joint 1") fits a column's panel
PaperPanel Titled(PaperPanel p, const Side& side, const std::string& what) {
  // the letter too: two laws may shorten to the same word (fig02_gravity: K = 50·M(q0) and
  // 50·M(q0) − G(q0) are both "coupled"), the caption tells them apart by it
  p.title = side.letter + " " + side.words + (what.empty() ? "" : ", " + what);
  p.short_title = side.letter + " " + side.short_words + (what.empty() ? "" : ", " + what);
  return p;
}

PaperPanel TimePanel(const std::string& y_label) {
  PaperPanel p = AxesPanel("t (s)", y_label);
  p.time_axis = true;
  return p;
}

void AddOverTime(PaperPanel& p, const Recording* r, const std::string& column, const std::string& label, int style,
                 int dash, double factor = 1, bool from_start = false) {
  Series y = RecordedColumn(r, column);
  const double start = from_start && !y.empty() ? y.front() : 0;
  p.series.push_back({RecordedColumn(r, "time"), Scaled(std::move(y), factor, start), label, style, false, dash});
}

PaperFigure Grid(const ScenarioFile& file, int rows, int columns) {
  PaperFigure fig;
  fig.rows = rows;
  fig.columns = columns;
  fig.width_pt = PaperWidthPt(file);
  fig.legend = LegendPlace::kBelow;  // the panels get the page's width
  return fig;
}

// The stretches a person acts on the robot: pushes, the guided motion, holds (shaded in the
// time panels). A hold that waits for an event has no time in the scenario: its earliest.
std::vector<PaperInterval> Intervals(const ScenarioFile& file) {
  std::vector<PaperInterval> out;
  if (file.variants.empty()) return out;
  const VirtualCouplingSpec* v = file.variants.front().virtual_coupling();
  if (!v) return out;
  for (const InteractionSpec& i : v->interactions) {
    if (const auto* p = std::get_if<PushSpec>(&i)) out.push_back({p->start, p->start + p->duration, "push"});
    if (const auto* g = std::get_if<GuideSpec>(&i)) {
      const double end = g->path == GuidePath::kEllipse ? g->start + g->period * g->cycles : g->start + g->draw + g->hold;
      out.push_back({g->start, end, "guided"});
    }
    if (const auto* h = std::get_if<HoldSpec>(&i)) {
      if (h->trigger.event == TriggerEvent::kTime) out.push_back({h->trigger.after, h->trigger.after + h->duration, "hold"});
    }
  }
  return out;
}

// A hold that waits for an event grabs at a time of each run's own: found in its recording as
// the hold finds it (hold.cc): the first equilibrium crossing of the watched joint, or the
// first speed peak, after `after`. The scenario's q_ref is the equilibrium (else q(0)).
std::vector<PaperInterval> EventHolds(const Scenario* s, const Recording* r) {
  std::vector<PaperInterval> out;
  if (!s || !r || !s->virtual_coupling()) return out;
  for (const InteractionSpec& i : s->virtual_coupling()->interactions) {
    const auto* h = std::get_if<HoldSpec>(&i);
    if (!h || h->trigger.event == TriggerEvent::kTime) continue;
    const Series t = RecordedColumn(r, "time"), q = RecordedColumn(r, "q:" + h->trigger.joint), qd = RecordedColumn(r, "qd:" + h->trigger.joint);
    if (t.empty() || q.size() != t.size() || qd.size() != t.size()) continue;
    double q0 = q.front();
    const std::vector<std::string>& joints = s->stiffness.joints.empty() ? s->joints : s->stiffness.joints;
    for (size_t k = 0; k < joints.size() && k < s->stiffness.q_ref.size(); ++k) {
      if (joints[k] == h->trigger.joint) q0 = s->stiffness.q_ref[k];
    }
    double peak = 0, trough = INFINITY;
    for (size_t k = 1; k < t.size(); ++k) {
      if (t[k] < h->trigger.after) continue;
      bool fire;
      if (h->trigger.event == TriggerEvent::kZeroCrossing) {
        fire = (q[k] - q0 > 0) != (q[k - 1] - q0 > 0);
      } else {
        const double v = std::fabs(qd[k]);
        if (v < trough) trough = peak = v;
        peak = std::max(peak, v);
        fire = peak - trough > 1e-6 && v < 0.99 * peak;
      }
      if (fire) {
        out.push_back({t[k], t[k] + h->duration, "hold"});
        break;
      }
    }
  }
  return out;
}

std::string IntervalWords(const std::vector<PaperInterval>& intervals, bool event_holds = false) {
  if (intervals.empty()) return event_holds ? " Shaded in the time panels: each run's hold, from where it grabbed." : "";
  std::string out = " Shaded in the time panels: ";
  char buffer[96];
  for (size_t i = 0; i < intervals.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%s%s, t = %g–%g s", i ? "; " : "", intervals[i].label.c_str(), intervals[i].t0,
                  intervals[i].t1);
    out += buffer;
  }
  return out + (event_holds ? "; each run's hold, from where it grabbed." : ".");
}

// "Fig. 2", "Figs. 3 and 4": the paper's numbers the file declares (none: "Figure")
std::string FigureWords(const std::vector<int>& paper) {
  if (paper.empty()) return "Figure";
  std::string out = paper.size() > 1 ? "Figs. " : "Fig. ";
  for (size_t i = 0; i < paper.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == paper.size() ? " and " : ", ") + std::to_string(paper[i]);
  }
  return out;
}

std::string FigureWord(const std::vector<int>& paper, size_t k) {
  return k < paper.size() ? "Fig. " + std::to_string(paper[k]) : "Figure";
}

std::string LegendWords(const std::vector<Side>& sides) {
  std::string out;
  for (size_t i = 0; i < sides.size(); ++i) out += (i ? "; " : "") + sides[i].letter + " " + sides[i].words;
  return out;
}

// Fig. 2: one panel per variant, each joint's q against q̇ (the paper's two phase plots),
// colour for the joint, thin and solid: the orbits are dense.
PaperFigure PhasePlots(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  const std::vector<std::string> joints = FigureJoints(file, runs);
  const std::vector<Side> sides = Sides(spec, file, joints.size());
  const int n = static_cast<int>(sides.size());
  const int columns = std::min(n, PaperWidthPt(file) < kTextWidthPt ? 2 : 3);
  const int rows = (n + columns - 1) / columns;
  PaperFigure fig = Grid(file, rows, columns);
  // more variants than columns (fig02_gravity): a column per group of laws, as they are listed
  // (the large swing, then the small one), a row per law
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  const bool groups = rows > 1 && n == rows * columns && columns < 3;
  if (groups) {
    for (int i = 0; i < n; ++i) order[i] = (i % columns) * rows + i / columns;
  }
  for (int k = 0; k < n; ++k) {
    const Side& side = sides[order[k]];
    PaperPanel p = Titled(AxesPanel("q (rad)", "q̇ (rad/s)"), side, "");
    for (size_t j = 0; j < joints.size(); ++j) {
      p.series.push_back({RecordedColumn(Find(runs, side.run), "q:" + joints[j]), RecordedColumn(Find(runs, side.run), "qd:" + joints[j]),
                          JointWords(joints[j]), 2 + static_cast<int>(j), false, 0});
    }
    fig.panels.push_back(std::move(p));
  }
  if (groups) {
    ShareColumnRanges(fig);
  } else {
    ShareRowRanges(fig);
  }
  fig.caption = FigureWords(spec.paper) + ". Phase plots, q_i against q̇_i of each joint (" +
                (file.report.title.empty() ? file.name : file.report.title) + ")" +
                std::string(rows > 1 ? "; a row per law, a column per group of variants as the file lists them" : "") + ": " +
                LegendWords(sides) + ".";
  return fig;
}

// a row per joint, a column per variant: q against q̇ (Figs. 3, 5, 7-8), colour the variant's
void AddPhaseRows(PaperFigure& fig, const std::vector<Side>& sides, const RecordingsByRun& runs,
                  const std::vector<std::string>& joints) {
  for (const std::string& j : joints) {
    for (const Side& side : sides) {
      PaperPanel p = Titled(AxesPanel("q (rad)", "q̇ (rad/s)"), side, JointWords(j));
      const Recording* r = Find(runs, side.run);
      p.series.push_back({RecordedColumn(r, "q:" + j), RecordedColumn(r, "qd:" + j), side.words, side.style, false, 0});
      fig.panels.push_back(std::move(p));
    }
  }
}

// Figs. 3|4 and 5|6: per variant a column; a row per joint (q against q̇: Fig. 3, 5), then the
// end effector's path in the x-z plane and its displacement from its start over time (4, 6).
PaperFigure JointPhases(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs, int part) {
  const std::vector<std::string> joints = FigureJoints(file, runs);
  const std::vector<Side> sides = Sides(spec, file, joints.size());
  const bool phases = part != 2, end_effector = part != 1;
  PaperFigure fig = Grid(file, (phases ? joints.size() : 0) + (end_effector ? 2 : 0), sides.size());
  fig.intervals = Intervals(file);
  if (phases) AddPhaseRows(fig, sides, runs, joints);
  if (end_effector) {
    // the path in the x-z plane (the push's line, the guided ellipse), equal scales
    for (const Side& side : sides) {
      const Recording* r = Find(runs, side.run);
      Series x = RecordedColumn(r, "ee:x"), z = RecordedColumn(r, "ee:z");
      const double x0 = x.empty() ? 0 : x.front(), z0 = z.empty() ? 0 : z.front();
      PaperPanel p = Titled(AxesPanel("x − x(0) (mm)", "z − z(0) (mm)", true), side, "path");
      p.series.push_back({Scaled(std::move(x), 1000, x0), Scaled(std::move(z), 1000, z0), side.words, side.style, false, 0});
      fig.panels.push_back(std::move(p));
    }
    // x, y, z over time: three sparse curves in one panel, told apart by dashes too
    for (const Side& side : sides) {
      PaperPanel p = Titled(TimePanel("displacement (mm)"), side, "x, y, z");
      const char* axes[] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        AddOverTime(p, Find(runs, side.run), std::string("ee:") + axes[a], std::string("end effector ") + axes[a], 2 + a, a,
                    1000, true);
      }
      fig.panels.push_back(std::move(p));
    }
  }
  ShareRowRanges(fig);
  // what the hand does, from the scenario's own interactions
  bool guided = false;
  for (const PaperInterval& in : fig.intervals) guided = guided || in.label == "guided";
  const std::string what = guided ? "Guided by the hand" : "After a push";
  const std::string first = FigureWord(spec.paper, 0), second = FigureWord(spec.paper, 1);
  const std::string phase_words = "phase plots, q against q̇, of " + [&] {
    std::string j;
    for (size_t k = 0; k < joints.size(); ++k) j += (k ? (k + 1 == joints.size() ? " and " : ", ") : "") + JointWords(joints[k]);
    return j;
  }();
  const std::string ee_words = "the end effector's path in the x–z plane (equal scales) and its displacement from the start over time";
  fig.caption = (part == 1   ? first + ". " + what + ": " + phase_words
                 : part == 2 ? second + ". " + what + ": " + ee_words
                             : FigureWords(spec.paper) + ". " + what + ": " + phase_words + " (" + first + "), then " +
                                   ee_words + " (" + second + ")") +
                ". Columns: " + LegendWords(sides) + "." + (end_effector ? IntervalWords(fig.intervals) : "");
  return fig;
}

// Figs. 7-8: q2 and q4 phase plots, then each joint's energy E_i over time (the transfer).
PaperFigure EnergyTransfer(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  const std::vector<std::string> joints = FigureJoints(file, runs);
  const std::vector<Side> sides = Sides(spec, file, joints.size());
  PaperFigure fig = Grid(file, joints.size() + 1, sides.size());
  fig.intervals = Intervals(file);
  AddPhaseRows(fig, sides, runs, joints);
  for (const Side& side : sides) {
    PaperPanel p = Titled(TimePanel("energy (J)"), side, "E_i");
    p.intervals = EventHolds(PaperVariant(file, side.run), Find(runs, side.run));
    for (size_t j = 0; j < joints.size(); ++j) {
      AddOverTime(p, Find(runs, side.run), "E_joint:" + joints[j], "energy of " + JointWords(joints[j]), 2 + j, j);
    }
    fig.panels.push_back(std::move(p));
  }
  ShareRowRanges(fig);
  fig.caption = FigureWords(spec.paper) + ". Energy transfer between the joints when one is held: phase plots, q against q̇, then each "
                "joint's energy E_i = M_ii q̇_i²/2 + K_ii δ_i²/2 over time. Columns: " +
                LegendWords(sides) + "." + IntervalWords(fig.intervals, !fig.panels.back().intervals.empty());
  return fig;
}

// |v_EE| from the recorded positions (central differences): the runs record ee:x|y|z, not the
// velocity, so the speed is the derivative of what the other panels show.
Series EndEffectorSpeed(const Recording* r) {
  const Series t = RecordedColumn(r, "time"), x = RecordedColumn(r, "ee:x"), y = RecordedColumn(r, "ee:y"), z = RecordedColumn(r, "ee:z");
  const size_t n = std::min({t.size(), x.size(), y.size(), z.size()});
  Series v(n, 0.0);
  for (size_t k = 0; k < n && n >= 2; ++k) {
    const size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    const double dt = t[b] - t[a];
    v[k] = dt > 0 ? std::sqrt(std::pow(x[b] - x[a], 2) + std::pow(y[b] - y[a], 2) + std::pow(z[b] - z[a], 2)) / dt : 0;
  }
  return v;
}

// Figs. 10 and 12: motor positions θ, the control u = θ̇ with its bounds, link velocities q̇,
// the end effector's speed, link energies (kinetic per link and the springs' total) and the
// cross-coupling energies E_cross,i (Eq. 16-17) over time.
PaperFigure Throw(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  const std::vector<std::string> joints = FigureJoints(file, runs);
  const std::vector<Side> sides = Sides(spec, file, joints.size());
  PaperFigure fig = Grid(file, 6, sides.size());
  for (const char* row : {"theta", "u", "qd", "speed", "link", "cross"}) {
    for (const Side& side : sides) {
      const Recording* r = Find(runs, side.run);
      const Scenario* s = PaperVariant(file, side.run);
      const std::string name(row);
      PaperPanel p = Titled(TimePanel(name == "theta"   ? "θ (rad)"
                                      : name == "u"     ? "u (rad/s)"
                                      : name == "qd"    ? "q̇ (rad/s)"
                                      : name == "speed" ? "v_EE (m/s)"
                                                        : "energy (J)"),
                            side,
                            name == "theta"   ? "motor θ"
                            : name == "u"     ? "control u"
                            : name == "qd"    ? "link q̇"
                            : name == "speed" ? "EE speed"
                            : name == "link"  ? "energies"
                                              : "E_cross,i");
      for (size_t j = 0; j < joints.size(); ++j) {
        const std::string label = JointWords(joints[j]) + " / link " + std::to_string(j + 1);
        const int style = 2 + static_cast<int>(j), dash = static_cast<int>(j);
        if (name == "theta") AddOverTime(p, r, "theta:" + joints[j], label, style, dash);
        if (name == "u") AddOverTime(p, r, "u:" + joints[j], label, style, dash);
        if (name == "qd") AddOverTime(p, r, "qd:" + joints[j], label, style, dash);
        if (name == "link") AddOverTime(p, r, "E:kin:link" + std::to_string(j + 1), label, style, dash);
        if (name == "cross") AddOverTime(p, r, "E_cross:" + joints[j], label, style, dash);
      }
      if (name == "u" && s && s->optimal_control()) {
        const double b = s->optimal_control()->theta_dot_max;
        p.y_bounds = {-b, b};
      }
      if (name == "speed") p.series.push_back({RecordedColumn(r, "time"), EndEffectorSpeed(r), side.words, side.style, false, 0});
      if (name == "link") AddOverTime(p, r, "E:spring", "spring energy, all joints", 6, 0);
      if (name == "cross") {
        // a diagonal K has no coupling terms: say so, or the flat line reads as a missing one
        bool zero = true;
        for (const PaperSeries& ps : p.series) for (double e : ps.y) zero = zero && std::fabs(e) < 1e-12;
        if (zero && !p.series.empty()) {
          p.title = side.letter + " " + side.short_words + ", E_cross,i = 0";
          p.short_title = side.letter + " E_cross,i = 0";
        }
      }
      fig.panels.push_back(std::move(p));
    }
  }
  ShareRowRanges(fig);
  // the paper's throw figure is the first number (the second is its animation, the frames)
  fig.caption = FigureWord(spec.paper, 0) + ". " + (file.report.title.empty() ? file.name : file.report.title) +
                ", over time: motor positions θ, the control u = θ̇ (dashed grey: its bounds ±θ̇_max), link "
                "velocities q̇, the end effector's speed v_EE = |ṗ_EE| (differentiated from the recorded positions), the links' kinetic "
                "energies with the springs' total, and the cross-coupling energies E_cross,i (Eq. 16-17, zero for a "
                "diagonal K). Columns: " +
                LegendWords(sides) + ".";
  return fig;
}

}  // namespace

PaperFigure BuildPaperFigure(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs,
                             int part) {
  switch (spec.kind) {
    case PaperKind::kPhasePlots: return PhasePlots(spec, file, runs);
    case PaperKind::kJointPhases: return JointPhases(spec, file, runs, part);
    case PaperKind::kEnergyTransfer: return EnergyTransfer(spec, file, runs);
    case PaperKind::kThrow: return Throw(spec, file, runs);
    case PaperKind::kSlingshot: return SlingshotFigure(spec, file, runs);
    case PaperKind::kVariableStiffness: return VariableStiffnessFigure(spec, file, runs);
  }
  return {};
}

}  // namespace xstiff
