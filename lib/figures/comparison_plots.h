// The report's plots beside the paper figures, drawn by the same stack (plot/paper_plot.h)
// so they read alike: the same colour for coupled and for uncoupled, words for the variants,
// units on the axes, the legend below the panels, never on the data.
//   phase_compare.png: every variant's q against q̇, a panel per joint
//   sweep_<metric>.png: a metric over a sweep, category names on a categorical axis, a log
//     axis where the values span decades
#pragma once

#include <string>
#include <vector>

#include "figures/sweep_table.h"
#include "plot/paper_figure.h"
#include "render/state_trajectory.h"
#include "scenario/scenario.h"

namespace xstiff {

struct PhaseRun {
  const Scenario* scenario;       // its law names it
  const StateTrajectory* traj;    // (not owned)
};

// A panel per joint (`joints`: the scenario's; their qpos/dof addresses in `qposadr`,
// `dofadr`), each run one colour. `left_out`: the variants not drawn (more than the
// colours), which the caption then names as a count.
PaperFigure PhaseCompareFigure(const std::vector<PhaseRun>& runs, const std::vector<std::string>& joints,
                               const std::vector<int>& qposadr, const std::vector<int>& dofadr, size_t left_out = 0);

// The metric of `table` over sweep axis `x_axis` of `file`: one line per variant as written
// and value of the other axes, a circle at each grid point. Empty panels when nothing has a value.
PaperFigure SweepFigure(const ScenarioFile& file, const SweepTable& table, size_t x_axis);

// The series of `panel` drawn in the same colour and dash as an earlier one, as readable
// lines ("'a' looks like 'b'"): a figure that would need them told apart is not drawn.
std::vector<std::string> AlikeSeries(const PaperPanel& panel);

// Whether values (all of them) span more than two decades and are all positive: a log axis.
bool SpansDecades(const std::vector<double>& values);

// The metric's unit for an axis label ("rad/s", "m/s", "—" for a ratio), from its name.
std::string MetricUnit(const std::string& metric);

}  // namespace xstiff
