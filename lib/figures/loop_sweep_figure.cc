#include "figures/loop_sweep_figure.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "figures/paper_words.h"

namespace xstiff {

PaperFigure LoopSweepFigure(const ScenarioFile& file, const std::vector<LoopSweepRun>& runs) {
  PaperFigure fig;
  fig.width_pt = kColumnWidthPt;
  fig.rows = 2;
  fig.row_height_pt = 150;
  fig.legend = LegendPlace::kBelow;
  PaperPanel error = AxesPanel("K#dP#u (N·m·s/rad)", "|v#dEE#u − v#dEE, ideal#u| / v#dEE, ideal#u");
  PaperPanel torque = AxesPanel("K#dP#u (N·m·s/rad)", "peak motor torque (N·m)");
  error.title = "end-effector speed at T against ideal motors";
  torque.title = "peak |τ| over the throw and the motors";
  for (PaperPanel* p : {&error, &torque}) p->x_log = p->y_log = true;
  torque.y_bounds = {std::log10(kPandaTorqueLimit)};

  std::vector<const Scenario*> scenarios;
  for (const LoopSweepRun& run : runs) {
    const Recording& table = run.table;
    PaperSeries e, t;
    for (size_t r = 0; r < table.rows(); ++r) {
      const double kp = table.at(r, table.Find("kp"));
      const double err = table.at(r, table.Find("speed_error")), tau = table.at(r, table.Find("tau_peak"));
      if (table.at(r, table.Find("diverged")) != 0 || !(kp > 0)) continue;
      if (err > 0) e.x.push_back(std::log10(kp)), e.y.push_back(std::log10(err));
      if (tau > 0) t.x.push_back(std::log10(kp)), t.y.push_back(std::log10(tau));
    }
    std::ostringstream label;
    label << VariantWords(*run.scenario) << ", B = " << std::setprecision(3) << run.scenario->motors->inertia(0, 0) << " kg·m²";
    e.label = label.str();
    e.points = t.points = true;
    error.series.push_back(std::move(e));
    torque.series.push_back(std::move(t));
    scenarios.push_back(run.scenario);
  }
  // colours by law as everywhere in the report; a law's several B by their dash
  const std::vector<int> styles = VariantStyles(scenarios);
  std::map<int, int> dashes;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const int dash = dashes[styles[i]]++;
    for (PaperPanel* p : {&error, &torque}) {
      p->series[i].style = styles[i];
      p->series[i].dash = dash;
    }
  }
  fig.caption = file.name + ": the ideal-motor optimum replayed through a motor velocity loop τ = K_P(θ̇_d − θ̇) (Eq. 11) "
                "on motors of inertia B (Eq. 9). Top: the end-effector speed's relative error at T against the ideal replay "
                "(θ̇ = u); a slope of −1 is first-order convergence in ε = 1/K_P. Bottom: the peak motor torque; the line is "
                "the Panda's 87 N·m (joints 1-4).";
  fig.panels = {std::move(error), std::move(torque)};
  return fig;
}

}  // namespace xstiff
