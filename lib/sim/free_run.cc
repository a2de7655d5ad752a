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

// the motor side's columns (Eq. 9), after the core ones: θ, θ̇ and τ per motor, the motors'
// kinetic energy (also in E:total) and the power θ̇ᵀτ of their torques
std::vector<std::string> MotorColumns(const Scenario& s) {
  std::vector<std::string> columns;
  if (!s.motor_side()) return columns;
  for (const char* prefix : {"theta:", "thetad:", "tau:"}) {
    for (const std::string& j : s.motors->joints) columns.push_back(prefix + j);
  }
  columns.push_back("E:motor");
  columns.push_back("P:motor");
  columns.push_back("W:motor");
  return columns;
}

// positions, site poses and M(q) at the current state, then the row
Simulation::Energies Sample(Simulation& sim, RecordPoint site, std::vector<double>& row) {
  sim.UpdatePositionStage();
  const Simulation::Energies e = sim.ComputeEnergies();
  size_t c = FillRecordingRow(sim.data(), sim.joints(), site, e, row.data());
  if (const MotorSide* motor = sim.motor()) {
    for (const Eigen::VectorXd& v : {motor->Theta(sim.data()), motor->ThetaRate(sim.data()), motor->Torque(sim.data())}) {
      for (int i = 0; i < v.size(); ++i) row[c++] = v[i];
    }
    row[c++] = e.motor;
    row[c++] = motor->Power(sim.data());
    row[c++] = motor->Work(sim.data());
  }
  return e;
}

}  // namespace

RunResult RunFreeSimulation(const Scenario& s) {
  Simulation sim(s);
  const RecordPoint site = RequireSiteOrBody(sim.model(), s.record.site);
  RunResult result;
  std::vector<std::string> columns = RecordingColumns(sim.joints());
  for (std::string& c : MotorColumns(s)) columns.push_back(std::move(c));
  result.recording = Recording(std::move(columns));
  result.warnings = sim.warnings();

  const long steps = std::lround(s.duration / s.timestep);
  const long steps_per_sample = std::max(1L, std::lround(1.0 / (s.record.rate * s.timestep)));
  result.recording.Reserve(static_cast<size_t>(steps / steps_per_sample + 1));
  std::vector<double> row(result.recording.columns().size());

  // driven motors take their command from the profile at each step's middle (exact for a
  // linear piece), before the first sample so that τ(0) is recorded as it acts
  const bool driven = s.motors && s.motors->driven();
  auto command = [&](long step) { sim.SetMotorCommand(MotorCommandAt(*s.motors, (step - 0.5) * s.timestep)); };
  if (driven) command(1);
  const Simulation::Energies e0 = Sample(sim, site, row);
  result.recording.Append(row.data());
  // energy growth is checked on the samples (their energies are computed anyway); the sample
  // that shows the blow-up is kept as the last row
  const double scale = EnergyScale(sim.model(), e0);
  ConstraintLog constraints;
  constraints.Observe(sim.data(), 0);
  // driven motors do work: the energy can grow legitimately, so no energy-growth check for them
  const double energy_growth = driven ? 0 : s.divergence.energy_growth;
  for (long step = 1; step <= steps; ++step) {
    if (driven) command(step);
    sim.Step();
    ThrowIfInterrupted(sim.time());
    constraints.Observe(sim.data(), step * s.timestep);
    std::string reason = sim.DivergenceReason();
    if (reason.empty() && step % steps_per_sample == 0) {
      const Simulation::Energies e = Sample(sim, site, row);
      result.recording.Append(row.data());
      reason = EnergyGrowthReason(e.total(), e0.total(), scale, energy_growth);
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
