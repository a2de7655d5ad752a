#include "sim/free_run.h"

#include <algorithm>
#include <cmath>

#include "common/cancellation.h"
#include "scenario/scenario_model.h"
#include "sim/constraint_log.h"
#include "sim/recording_row.h"
#include "sim/simulation.h"

namespace xstiff {
namespace {

// positions, site poses and M(q) at the current state, then the row
Simulation::Energies Sample(Simulation& sim, RecordPoint site, std::vector<double>& row) {
  sim.UpdatePositionStage();
  const Simulation::Energies e = sim.ComputeEnergies();
  FillRecordingRow(sim.data(), sim.joints(), site, e, row.data());
  return e;
}

}  // namespace

RunResult RunFreeSimulation(const Scenario& s) {
  Simulation sim(s);
  const RecordPoint site = RequireSiteOrBody(sim.model(), s.record.site);
  RunResult result;
  result.recording = Recording(RecordingColumns(sim.joints()));
  result.warnings = sim.warnings();

  const long steps = std::lround(s.duration / s.timestep);
  const long steps_per_sample = std::max(1L, std::lround(1.0 / (s.record.rate * s.timestep)));
  result.recording.Reserve(static_cast<size_t>(steps / steps_per_sample + 1));
  std::vector<double> row(result.recording.columns().size());

  const Simulation::Energies e0 = Sample(sim, site, row);
  result.recording.Append(row.data());
  // energy growth is checked on the samples (their energies are computed anyway); the sample
  // that shows the blow-up is kept as the last row
  const double scale = EnergyScale(sim.model(), e0);
  ConstraintLog constraints;
  constraints.Observe(sim.data(), 0);
  for (long step = 1; step <= steps; ++step) {
    sim.Step();
    ThrowIfInterrupted(sim.time());
    constraints.Observe(sim.data(), step * s.timestep);
    std::string reason = sim.DivergenceReason();
    if (reason.empty() && step % steps_per_sample == 0) {
      const Simulation::Energies e = Sample(sim, site, row);
      result.recording.Append(row.data());
      reason = EnergyGrowthReason(e.total(), e0.total(), scale, s.divergence.energy_growth);
    }
    if (!reason.empty()) {
      result.ending = RunEnding::kDiverged;
      result.stop_time = step * s.timestep;  // not sim.time(): a bad qacc made MuJoCo reset it
      // a limit or contact this stiff is the usual cause: name what was pushing (within two
      // samples, the energy check's resolution)
      result.reason = constraints.WithActingBefore(sim.model(), reason, result.stop_time,
                                                   std::max(10 * s.timestep, 2.0 / s.record.rate));
      break;
    }
  }
  if (!result.diverged()) result.stop_time = sim.time();
  result.constraints = constraints.Activity(sim.model());
  for (int w = 0; w < mjNWARNING; ++w) {
    const int count = sim.data()->warning[w].number;
    if (count > 0) {
      result.warnings.push_back("MuJoCo warning type " + std::to_string(w) + " raised " + std::to_string(count) +
                                " times (last info " + std::to_string(sim.data()->warning[w].lastinfo) + ")");
    }
  }
  return result;
}

}  // namespace xstiff
