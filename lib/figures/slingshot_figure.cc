// The slingshot (§3.1, scenarios/slingshot.yaml) in one figure: a panel per draw direction
// (columns) and pose (rows). Each shows the end effector's path relative to where it started,
// in the frame of the drawing direction u: along −u ("opposite to the drawing direction",
// where the paper says the released motion goes) and off that line. The hand draws it to
// s = −|offset|; after the release a motion along −u runs along the horizontal axis, and any
// angle to it shows as a slope. Equal scales, so the angle on the page is the true angle.
#include <cmath>

#include "figures/paper_figures.h"
#include "figures/paper_words.h"

namespace xstiff {
namespace {

const GuideSpec* GuideOf(const Scenario& s) {
  const VirtualCouplingSpec* v = s.virtual_coupling();
  if (!v) return nullptr;
  for (const InteractionSpec& i : v->interactions) {
    if (const GuideSpec* g = std::get_if<GuideSpec>(&i)) return g;
  }
  return nullptr;
}

std::string Coordinate(const Scenario& s, const std::string& axis) {
  for (const SweepCoordinate& c : s.sweep) {
    if (c.axis == axis) return c.label;
  }
  return "";
}

// (t < release ? drawn : released) path of one run in the (along −u, off the line) frame, mm.
void AddPaths(PaperPanel& p, const Recording& r, const GuideSpec& g, const std::string& label, int style, bool drawn) {
  const int t = r.Find("time"), x = r.Find("ee:x"), y = r.Find("ee:y"), z = r.Find("ee:z");
  if (t < 0 || x < 0 || y < 0 || z < 0 || r.rows() == 0) return;
  const double norm = std::sqrt(g.offset[0] * g.offset[0] + g.offset[1] * g.offset[1] + g.offset[2] * g.offset[2]);
  if (!(norm > 0)) return;
  const double u[3] = {g.offset[0] / norm, g.offset[1] / norm, g.offset[2] / norm};
  const double release = g.start + g.draw + g.hold;
  const double p0[3] = {r.at(0, x), r.at(0, y), r.at(0, z)};
  // the hand's stretch a wide light band under the released motions (which run back over it):
  // it shows on both sides of a line along it, so no curve hides another
  PaperSeries before{{}, {}, drawn ? "drawn by the hand" : "", 8, false, 0};
  before.width_pt = 3.5;
  PaperSeries after{{}, {}, label + ", released", style, true, 0};
  for (size_t k = 0; k < r.rows(); ++k) {
    const double d[3] = {r.at(k, x) - p0[0], r.at(k, y) - p0[1], r.at(k, z) - p0[2]};
    const double along = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
    const double off = std::sqrt(std::max(0.0, d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - along * along));
    PaperSeries& into = r.at(k, t) < release ? before : after;
    into.x.push_back(-1000 * along);
    into.y.push_back(1000 * off);
  }
  if (drawn) p.series.insert(p.series.begin(), std::move(before));
  p.series.push_back(std::move(after));
}

}  // namespace

PaperFigure SlingshotFigure(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs) {
  std::vector<std::string> draws, poses;
  for (const SweepAxis& a : file.sweep) {
    if (a.name == "draw") draws = a.labels;
    if (a.name == "pose") poses = a.labels;
  }
  if (draws.empty()) draws = {""};
  if (poses.empty()) poses = {""};
  std::vector<const Scenario*> bases;
  for (const std::string& v : spec.variants) bases.push_back(PaperVariant(file, v));
  const std::vector<int> styles = VariantStyles(bases);
  PaperFigure fig;
  // a row per draw direction, a column per pose: two columns fit a journal's column
  fig.rows = draws.size();
  fig.columns = poses.size();
  fig.width_pt = PaperWidthPt(file);
  fig.legend = LegendPlace::kBelow;
  for (const std::string& draw : draws) {
    for (const std::string& pose : poses) {
      PaperPanel p = AxesPanel("along −u (mm)", "across u (mm)", true);
      p.title = "draw " + draw + ", " + pose;
      p.y_magnitude = true;
      for (size_t v = 0; v < spec.variants.size(); ++v) {
        for (const Scenario* s : PaperFigureRuns(spec, file)) {
          if (s->base_variant != spec.variants[v] || Coordinate(*s, "draw") != draw || Coordinate(*s, "pose") != pose) continue;
          auto it = runs.find(s->variant);
          const GuideSpec* g = GuideOf(*s);
          const std::string words = bases[v] ? VariantWords(*bases[v]) : spec.variants[v];
          if (it != runs.end() && g) AddPaths(p, it->second, *g, words, styles[v], v == 0);
        }
      }
      fig.panels.push_back(std::move(p));
    }
  }
  fig.caption = "Slingshot (§3.1). The hand draws the end effector back along u, holds it and lets go; a row per draw "
                "direction u, a column per pose. The path relative to the start, along −u and across it (mm, equal "
                "scales, so an angle on the page is the true angle). The wide light band: drawn by the hand (coupled run); "
                "then the released motion of each variant, a circle where it ends.";
  return fig;
}

}  // namespace xstiff
