#include "figures/run_pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "common/errors.h"
#include "figures/paper_figures.h"
#include "figures/paper_words.h"
#include "metrics/principal_plane.h"
#include "plot/nice_ticks.h"

namespace xstiff {
namespace {

using Series = std::vector<double>;

constexpr double kGap = std::numeric_limits<double>::quiet_NaN();

// A recorded column with every value a figure cannot draw made a gap: the plot leaf leaves
// out non-finite points, and a diverged run's 1e300 would otherwise stretch the axes to it.
Series DrawableColumn(const Recording& rec, const std::string& name) {
  Series v = RecordedColumn(&rec, name);
  for (double& x : v) x = Plottable(x) ? x : kGap;
  return v;
}

// A screen figure: the text width, 8 pt text (plot/paper_layout.h), the legend below the
// panels, never on the data.
PaperFigure ScreenFigure(int rows, int columns) {
  PaperFigure fig;
  fig.width_pt = kTextWidthPt;
  fig.rows = rows;
  fig.columns = columns;
  fig.legend = LegendPlace::kBelow;
  return fig;
}

bool Slides(const std::string& joint, const std::vector<std::string>& slide_joints) {
  return std::find(slide_joints.begin(), slide_joints.end(), joint) != slide_joints.end();
}

// "(0.71, 0.00, 0.71)": a unit direction to two decimals, without a "-0.00" for a zero
std::string Direction(const double axis[3]) {
  auto c = [&](int i) { return std::fabs(axis[i]) < 0.005 ? 0.0 : axis[i]; };
  char text[64];
  std::snprintf(text, sizeof(text), "(%.2f, %.2f, %.2f)", c(0), c(1), c(2));
  return text;
}

// Colour and dash of each curve of the time panels, by what it is: a joint keeps its look in
// every panel (its q̇, its energy, its control), so one legend below serves them all. The
// joints' colours of the paper figures (black, orange, green, purple, sky blue, grey:
// plot/paper_plot.cc), then the same colours dashed; blue and vermillion stay the variants'.
class CurveLooks {
 public:
  PaperSeries Curve(Series t, Series y, const std::string& key, const std::string& label) {
    const int k = index_.emplace(key, static_cast<int>(index_.size())).first->second;
    return {std::move(t), std::move(y), label, kStyles[k % kColours], false, (k / kColours) % kDashKinds};
  }

 private:
  static constexpr int kColours = 6, kDashKinds = kPaperDashes;
  static constexpr int kStyles[kColours] = {2, 3, 4, 5, 7, 6};
  std::map<std::string, int> index_;
};

PaperPanel TimePanel(const std::string& title, const std::string& y_label) {
  PaperPanel p = AxesPanel("t (s)", y_label);
  p.title = title;
  p.time_axis = true;
  return p;
}

// The curves of every column named `prefix`<joint>, in column order, each in its joint's look.
void AddJointColumns(PaperPanel& p, const Recording& rec, const Series& t, const std::string& prefix, CurveLooks& looks) {
  for (const std::string& c : rec.columns()) {
    if (c.rfind(prefix, 0) != 0) continue;
    const std::string joint = c.substr(prefix.size());
    p.series.push_back(looks.Curve(t, DrawableColumn(rec, c), "joint:" + joint, JointWords(joint)));
  }
}

}  // namespace

PaperFigure RunPhasePortrait(const Recording& rec, const Scenario& s, const std::vector<std::string>& slide_joints) {
  const std::vector<std::string> joints = FigureJoints(s, rec);
  if (joints.empty()) throw InputError("the run recorded no joint (no q:<joint> column) to draw a phase portrait of");
  const int n = static_cast<int>(joints.size());
  const int columns = std::min(n, 3);  // a panel per joint, three to a row as phase_compare.png
  PaperFigure fig = ScreenFigure((n + columns - 1) / columns, columns);
  const int style = VariantStyles({&s}).front();
  const std::string words = VariantWords(s, joints.size());
  for (const std::string& j : joints) {
    const bool slide = Slides(j, slide_joints);
    PaperPanel p = AxesPanel(slide ? "q (m)" : "q (rad)", slide ? "q̇ (m/s)" : "q̇ (rad/s)");
    p.title = JointWords(j);
    // thin and solid: the orbit is dense (plot/paper_figure.h)
    p.series.push_back({DrawableColumn(rec, "q:" + j), DrawableColumn(rec, "qd:" + j), words, style, false, 0});
    fig.panels.push_back(std::move(p));
  }
  return fig;
}

PaperFigure RunEePath(const Recording& rec, const Scenario& s) {
  const Series x = DrawableColumn(rec, "ee:x"), y = DrawableColumn(rec, "ee:y"), z = DrawableColumn(rec, "ee:z");
  const size_t rows = std::min({x.size(), y.size(), z.size()});
  // the rows with a point to draw: one plane through them, the others gaps in the path
  std::vector<double> points;  // (n x 3) m
  std::vector<size_t> row_of;
  for (size_t k = 0; k < rows; ++k) {
    if (!std::isfinite(x[k]) || !std::isfinite(y[k]) || !std::isfinite(z[k])) continue;
    points.insert(points.end(), {x[k], y[k], z[k]});
    row_of.push_back(k);
  }
  const PrincipalPlane plane = FitPrincipalPlane(points.data(), row_of.size());
  const std::vector<double> uv = ProjectToPlane(plane, points.data(), row_of.size());
  PaperSeries path{Series(rows, kGap), Series(rows, kGap), "", VariantStyles({&s}).front(), false, 0};
  for (size_t i = 0; i < row_of.size(); ++i) {
    path.x[row_of[i]] = uv[2 * i];
    path.y[row_of[i]] = uv[2 * i + 1];
  }
  // how straight: second over first principal variance (0 for a line, 1 for a circle)
  char ratio[64];
  std::snprintf(ratio, sizeof(ratio), "var₂/var₁ = %.2g", plane.variance[0] > 0 ? plane.variance[1] / plane.variance[0] : 0.0);
  path.label = VariantWords(s) + ": " + ratio;

  PaperFigure fig = ScreenFigure(1, 1);
  PaperPanel p = AxesPanel("u along " + Direction(plane.axis[0]) + " (m)", "v along " + Direction(plane.axis[1]) + " (m)", true);
  p.title = "path of " + s.record.site + " in its principal plane";
  p.series.push_back(std::move(path));
  fig.panels.push_back(std::move(p));
  return fig;
}

PaperFigure RunTimeSeries(const Recording& rec, const Scenario& s, const std::vector<std::string>& slide_joints) {
  const Series t = DrawableColumn(rec, "time");
  const std::string rate = slide_joints.empty() ? "rad/s" : "rad/s or m/s";
  CurveLooks looks;
  std::vector<PaperPanel> panels;

  // the joints that take part (the scenario's), else every recorded velocity
  PaperPanel velocity = TimePanel("joint velocities q̇", "q̇ (" + rate + ")");
  if (s.joints.empty()) {
    AddJointColumns(velocity, rec, t, "qd:", looks);
  } else {
    for (const std::string& j : s.joints) {
      if (rec.Find("qd:" + j) >= 0) velocity.series.push_back(looks.Curve(t, DrawableColumn(rec, "qd:" + j), "joint:" + j, JointWords(j)));
    }
  }
  panels.push_back(std::move(velocity));

  // gravity and total as changes from t = 0: their absolute values (80 J of a Panda's links
  // above the floor) would squash kinetic and spring energy, the exchange the figure is about
  PaperPanel energy = TimePanel("energies", "E (J)");
  const std::pair<const char*, const char*> energies[] = {
      {"E:kin", "kinetic"}, {"E:spring", "spring"}, {"E:gravity", "gravity − E_g(0)"}, {"E:total", "total − E(0)"}};
  for (const auto& [column, label] : energies) {
    if (rec.Find(column) < 0) continue;
    Series e = DrawableColumn(rec, column);
    const std::string name(label);
    const double start = name.find("(0)") != std::string::npos && !e.empty() ? e.front() : 0;
    for (double& v : e) v -= start;
    energy.series.push_back(looks.Curve(t, std::move(e), column, name));
  }
  panels.push_back(std::move(energy));

  // a virtual-coupling run: each active joint's energy (Fig. 8: the transfer from q2 to q4)
  PaperPanel joint_energy = TimePanel("each joint's energy E_i = M_ii q̇_i²/2 + K_ii (q_i − q0_i)²/2", "E_i (J)");
  AddJointColumns(joint_energy, rec, t, "E_joint:", looks);
  panels.push_back(std::move(joint_energy));

  // a throw: the controls u = θ̇ (Figs. 10, 12)
  PaperPanel control = TimePanel("control u = motor velocity θ̇", "u (" + rate + ")");
  AddJointColumns(control, rec, t, "u:", looks);
  panels.push_back(std::move(control));

  // every panel on the run's time range
  double t0 = INFINITY, t1 = -INFINITY;
  for (double v : t) {
    if (std::isfinite(v)) t0 = std::min(t0, v), t1 = std::max(t1, v);
  }
  PaperFigure fig = ScreenFigure(0, 1);
  for (PaperPanel& p : panels) {
    if (p.series.empty()) continue;
    if (t0 <= t1) p.x_min = t0, p.x_max = t1;
    fig.panels.push_back(std::move(p));
  }
  fig.rows = static_cast<int>(fig.panels.size());
  // a time panel is a strip, wide and low, as the paper's Figs. 10 and 12: four of them and
  // the legend fit 9 in, a journal page's text height
  fig.row_height_pt = 150;
  fig.align_columns = true;
  return fig;
}

}  // namespace xstiff
