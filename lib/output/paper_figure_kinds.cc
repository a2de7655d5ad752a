// The paper-layout figures, one builder per kind (output/paper_figures.h). Variants sit side
// by side in columns on shared axes; rows are what the paper's figure shows.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "output/paper_figures.h"

namespace xstiff {
namespace {

using Series = std::vector<double>;

Series Column(const Recording* r, const std::string& name) {
  if (!r) return {};
  const int c = r->Find(name);
  if (c < 0) return {};
  Series v(r->rows());
  for (size_t k = 0; k < v.size(); ++k) v[k] = r->at(k, c);
  return v;
}

Series Scaled(Series v, double factor, double offset = 0) {
  for (double& x : v) x = factor * (x - offset);
  return v;
}

const Recording* Find(const RecordingsByRun& runs, const std::string& run) {
  auto it = runs.find(run);
  return it == runs.end() ? nullptr : &it->second;
}

// The joints that take part: the scenario's, else every joint recorded as q:<name>.
std::vector<std::string> Joints(const ScenarioFile& file, const RecordingsByRun& runs) {
  if (!file.variants.empty() && !file.variants.front().joints.empty()) return file.variants.front().joints;
  std::vector<std::string> joints;
  if (runs.empty()) return joints;
  for (const std::string& c : runs.begin()->second.columns()) {
    if (c.rfind("q:", 0) == 0) joints.push_back(c.substr(2));
  }
  return joints;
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
    }
    if (!(xlo <= xhi && ylo <= yhi)) continue;
    for (int c = 0; c < fig.columns; ++c) {
      const size_t i = r * fig.columns + c;
      if (i >= fig.panels.size()) break;
      fig.panels[i].x_min = xlo, fig.panels[i].x_max = xhi, fig.panels[i].y_min = ylo, fig.panels[i].y_max = yhi;
    }
  }
}

PaperPanel PhasePanel(const std::string& title, const Recording* r, const std::string& joint, int style,
                      const std::string& label) {
  PaperPanel p{title, "q (rad)", "q̇ (rad/s)", {}, false};
  p.series.push_back({Column(r, "q:" + joint), Column(r, "qd:" + joint), label, style, false});
  return p;
}

PaperPanel TimePanel(const std::string& title, const std::string& y_label) {
  return PaperPanel{title, "t (s)", y_label, {}, false};
}

void AddOverTime(PaperPanel& p, const Recording* r, const std::string& column, const std::string& label, int style,
                 double factor = 1, bool from_start = false) {
  Series y = Column(r, column);
  const double start = from_start && !y.empty() ? y.front() : 0;
  p.series.push_back({Column(r, "time"), Scaled(std::move(y), factor, start), label, style, false});
}

double RowHeight(int rows) { return rows <= 2 ? 230 : 190; }

PaperFigure Grid(const std::string& title, int rows, int columns) {
  PaperFigure fig;
  fig.title = title;
  fig.rows = rows;
  fig.columns = columns;
  fig.height_pt = RowHeight(rows) * rows + 30 + 30;  // the legend's row below
  fig.legend = LegendPlace::kBelow;                   // the panels get the page's width
  return fig;
}

// Fig. 2: one panel per variant, each joint's q against q̇ (the paper's two phase plots).
PaperFigure PhasePlots(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  const std::vector<std::string> joints = Joints(file, runs);
  // at most three a row (fig02_gravity: the large swing above, the small one below)
  const int columns = std::min<int>(3, spec.variants.size());
  const int rows = (static_cast<int>(spec.variants.size()) + columns - 1) / columns;
  PaperFigure fig = Grid(rows == 1 ? "Fig. 2 — phase plots of the elastic double pendulum"
                                   : "Fig. 2 under gravity — phase plots: large swing (top), small swing (bottom)",
                         rows, columns);
  for (const std::string& v : spec.variants) {
    PaperPanel p{v, "q (rad)", "q̇ (rad/s)", {}, false};
    for (size_t j = 0; j < joints.size(); ++j) {
      p.series.push_back({Column(Find(runs, v), "q:" + joints[j]), Column(Find(runs, v), "qd:" + joints[j]), joints[j],
                          static_cast<int>(j), false});
    }
    fig.panels.push_back(std::move(p));
  }
  ShareRowRanges(fig);
  return fig;
}

// a row per joint, a column per variant: q against q̇ (Figs. 3|4, 5|6, 7-8)
void AddPhaseRows(PaperFigure& fig, const PaperFigureSpec& spec, const RecordingsByRun& runs,
                  const std::vector<std::string>& joints) {
  for (const std::string& j : joints) {
    for (size_t v = 0; v < spec.variants.size(); ++v) {
      fig.panels.push_back(PhasePanel(spec.variants[v] + ", " + j, Find(runs, spec.variants[v]), j, v, spec.variants[v]));
    }
  }
}

// Figs. 3|4 and 5|6: per variant a column; a row per joint (q against q̇), then the end
// effector's path in the x-z plane and its displacement from its start over time.
PaperFigure JointPhases(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  const std::vector<std::string> joints = Joints(file, runs);
  const bool push = spec.stem == "fig03_04";
  PaperFigure fig = Grid(push ? "Figs. 3 | 4 — after a push in x: phase plots and end-effector position"
                              : "Figs. 5 | 6 — guided on an ellipse: phase plots and end-effector position",
                         joints.size() + 2, spec.variants.size());
  AddPhaseRows(fig, spec, runs, joints);
  // the path in the x-z plane (the push's line, the guided ellipse), equal scales
  for (size_t v = 0; v < spec.variants.size(); ++v) {
    const Recording* r = Find(runs, spec.variants[v]);
    Series x = Column(r, "ee:x"), z = Column(r, "ee:z");
    const double x0 = x.empty() ? 0 : x.front(), z0 = z.empty() ? 0 : z.front();
    PaperPanel p{spec.variants[v] + ", end-effector path", "x − x(0) (mm)", "z − z(0) (mm)", {}, true};
    p.series.push_back({Scaled(std::move(x), 1000, x0), Scaled(std::move(z), 1000, z0), spec.variants[v],
                        static_cast<int>(v), false});
    fig.panels.push_back(std::move(p));
  }
  for (const std::string& v : spec.variants) {
    PaperPanel p = TimePanel(v + ", end effector", "displacement (mm)");
    const char* axes[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      AddOverTime(p, Find(runs, v), std::string("ee:") + axes[a], std::string("end effector ") + axes[a], 2 + a, 1000, true);
    }
    fig.panels.push_back(std::move(p));
  }
  ShareRowRanges(fig);
  return fig;
}

// Figs. 7-8: q2 and q4 phase plots, then each joint's energy E_i over time (the transfer).
PaperFigure EnergyTransfer(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  const std::vector<std::string> joints = Joints(file, runs);
  PaperFigure fig = Grid("Figs. 7-8 — energy transfer from q2 to q4: phase plots and joint energies",
                         joints.size() + 1, spec.variants.size());
  AddPhaseRows(fig, spec, runs, joints);
  for (const std::string& v : spec.variants) {
    PaperPanel p = TimePanel(v + ", joint energies E_i", "energy (J)");
    for (size_t j = 0; j < joints.size(); ++j) {
      AddOverTime(p, Find(runs, v), "E_joint:" + joints[j], "energy of " + joints[j], 2 + j);
    }
    fig.panels.push_back(std::move(p));
  }
  ShareRowRanges(fig);
  return fig;
}

// Figs. 10 and 12: motor positions θ, link velocities q̇, link energies (kinetic per link and
// the springs' total) and the cross-coupling energies E_cross,i (Eq. 16-17) over time.
PaperFigure Throw(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  const std::vector<std::string> joints = Joints(file, runs);
  const bool pendulum = spec.stem == "fig10_11";
  PaperFigure fig = Grid(pendulum ? "Fig. 10 — optimal throw of the double pendulum: (a) coupled, (b) uncoupled"
                                  : "Fig. 12 — optimal throw of the shoulder/elbow arm: (a) coupled, (b) uncoupled",
                         4, spec.variants.size());
  fig.width_pt = 760;
  for (const char* row : {"theta", "qd", "link", "cross"}) {
    for (const std::string& v : spec.variants) {
      const Recording* r = Find(runs, v);
      const std::string name(row);
      PaperPanel p = TimePanel(v + (name == "theta"  ? ", motor positions θ"
                                    : name == "qd"   ? ", link velocities q̇"
                                    : name == "link" ? ", link kinetic and spring energies"
                                                     : ", E_cross,i (Eq. 16-17)"),
                               name == "theta" ? "θ (rad)" : name == "qd" ? "q̇ (rad/s)" : "energy (J)");
      for (size_t j = 0; j < joints.size(); ++j) {
        const std::string label = joints[j] + " / link " + std::to_string(j + 1);
        const int style = static_cast<int>(j);
        if (name == "theta") AddOverTime(p, r, "theta:" + joints[j], label, style);
        if (name == "qd") AddOverTime(p, r, "qd:" + joints[j], label, style);
        if (name == "link") AddOverTime(p, r, "E:kin:link" + std::to_string(j + 1), label, style);
        if (name == "cross") AddOverTime(p, r, "E_cross:" + joints[j], label, style);
      }
      if (name == "link") AddOverTime(p, r, "E:spring", "spring energy, all joints", 6);
      if (name == "cross") {
        // a diagonal K has no coupling terms: say so, or the flat line reads as a missing one
        bool zero = true;
        for (const PaperSeries& s : p.series) for (double e : s.y) zero = zero && std::fabs(e) < 1e-12;
        if (zero && !p.series.empty()) p.title = v + ", E_cross,i = 0 (K diagonal)";
      }
      fig.panels.push_back(std::move(p));
    }
  }
  ShareRowRanges(fig);
  return fig;
}

}  // namespace

PaperFigure BuildPaperFigure(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  switch (spec.kind) {
    case PaperKind::kPhasePlots: return PhasePlots(spec, file, runs);
    case PaperKind::kJointPhases: return JointPhases(spec, file, runs);
    case PaperKind::kEnergyTransfer: return EnergyTransfer(spec, file, runs);
    case PaperKind::kThrow: return Throw(spec, file, runs);
    case PaperKind::kSlingshot: return SlingshotFigure(spec, file, runs);
  }
  return {};
}

}  // namespace xstiff
