// The three pictures every run writes beside its CSV (docs/rendering.md), composed from the
// run's own recording as PaperFigures (plot/paper_figure.h) in memory; output/run_renders.cc
// picks their paths and writes them as PNG:
//   phase_portrait.png  a panel per joint, q against q̇ over the whole run (Fig. 2)
//   ee_path.png         the recorded point (ee:x|y|z, record.site) in its principal plane,
//                       equal scales, var₂/var₁ in the legend (Figs. 3-6)
//   timeseries.png      stacked time panels: joint velocities, energies, each joint's energy,
//                       the controls u (Figs. 8, 10, 12)
// Screen figures: the text width (kTextWidthPt), 8 pt text, the height from the rows. A
// diverged run's last rows (NaN, Inf, 1e300: not Plottable, plot/nice_ticks.h) are gaps in the
// curves and stay out of the ranges.
#pragma once

#include <string>
#include <vector>

#include "plot/paper_figure.h"
#include "record/recording.h"
#include "scenario/scenario.h"

namespace xstiff {

// A panel per joint (the scenario's joints, else every joint recorded as q:<name>), q against
// q̇, the run's colour (figures/paper_words.h VariantStyles). `slide_joints`: the model's slide
// joints, drawn in m and m/s; every other joint turns (rad, rad/s).
PaperFigure RunPhasePortrait(const Recording& rec, const Scenario& s, const std::vector<std::string>& slide_joints);

// The recorded point's path in the principal plane of its Plottable points (metrics/
// principal_plane.h), in m on equal scales, so a straight path looks straight and a circle
// round; the axes' directions in their labels, var₂/var₁ (how straight) in the legend.
PaperFigure RunEePath(const Recording& rec, const Scenario& s);

// Panels stacked on one time range: joint velocities (the scenario's joints, else every qd:
// column), the energies (kinetic, spring, gravity and total as changes from t = 0), each
// joint's energy (E_joint:*) and the controls (u:*) where recorded. Any number of curves in a
// panel: a curve's colour and dash say what it is, the same in every panel of the figure.
PaperFigure RunTimeSeries(const Recording& rec, const Scenario& s, const std::vector<std::string>& slide_joints);

}  // namespace xstiff
