#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "batch/interrupt.h"

#include "common/errors.h"
#include "ocp/run_optimal_control.h"
#include "virtual/virtual_coupling_run.h"
#include "stiffness/bias_cancellation.h"
#include "stiffness/stiffness_builder.h"
#include "scenario/scenario_model.h"

namespace xstiff {

Simulation::Simulation(const Scenario& s) : m_(PrepareModel(s)) {
  d_ = MakeData(m_.get());
  joints_ = ScalarJoints(m_.get());
  XSTIFF_CHECK(static_cast<int>(s.initial.q.size()) == m_->nq && static_cast<int>(s.initial.qd.size()) == m_->nv);
  mju_copy(d_->qpos, s.initial.q.data(), m_->nq);
  mju_copy(d_->qvel, s.initial.qd.data(), m_->nv);

  BuiltStiffness built = BuildStiffness(m_.get(), s.stiffness, s.initial.q);
  warnings_ = built.warnings;
  forces_ = std::make_unique<PassiveForceSet>(m_.get(), d_.get());
  auto spring = MakeSpringForce(m_.get(), std::move(built));
  spring_ = spring.get();
  forces_->Push(std::move(spring));
  if (s.cancel_bias) forces_->Push(std::make_unique<BiasCancellation>(m_.get()));
  Forward();
}

void Simulation::Step() {
  ScopedPassiveBinding bind(*forces_);
  mj_step(m_.get(), d_.get());
}

void Simulation::Forward() {
  ScopedPassiveBinding bind(*forces_);
  mj_forward(m_.get(), d_.get());
}

void Simulation::UpdatePositionStage() {
  mj_kinematics(m_.get(), d_.get());
  mj_comPos(m_.get(), d_.get());
  mj_crb(m_.get(), d_.get());
}

Simulation::Energies Simulation::ComputeEnergies() {
  // computed here rather than by mj_energyPos/Vel, which MuJoCo 2.2.2 leaves at zero unless
  // the energy flag makes every step pay for them
  const mjModel* m = m_.get();
  mjData* d = d_.get();
  Energies e;
  std::vector<mjtNum> Mqd(m->nv);
  mj_mulM(m, d, Mqd.data(), d->qvel);
  e.kinetic = 0.5 * mju_dot(Mqd.data(), d->qvel, m->nv);
  for (int b = 1; b < m->nbody; ++b) e.gravity -= m->body_mass[b] * mju_dot3(m->opt.gravity, d->xipos + 3 * b);
  e.spring = spring_->Energy(m, d);
  return e;
}

std::string DivergenceReason(const mjModel* m, const mjData* d) {
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return "non-finite joint position";
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return "non-finite joint velocity";
  }
  if (d->warning[mjWARN_BADQACC].number > 0) return "MuJoCo: NaN, Inf or huge value in qacc (state was reset)";
  return "";
}

double EnergyScale(const mjModel* m, const Simulation::Energies& e0) {
  constexpr double kFloor = 1e-9;  // J: a run that starts with nothing to trade (at rest, no gravity)
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  const double fall = mass * mju_norm3(m->opt.gravity) * 2 * m->stat.extent;
  return std::max(kFloor, e0.kinetic + std::abs(e0.spring) + fall);
}

std::string EnergyGrowthReason(double e_total, double e0_total, double scale, double energy_growth) {
  // written so that a NaN energy is not taken for growth: that is DivergenceReason's case
  if (energy_growth <= 0 || !(e_total - e0_total > energy_growth * scale)) return "";
  std::ostringstream out;
  out << std::setprecision(4) << "energy blow-up: E_total rose " << e_total - e0_total << " J above E(0) = " << e0_total
      << " J, more than divergence.energy_growth = " << energy_growth << " x the energy scale " << scale << " J";
  return out.str();
}

std::string Simulation::DivergenceReason() const { return xstiff::DivergenceReason(m_.get(), d_.get()); }

std::vector<std::string> RecordingColumns(const std::vector<ScalarJoint>& joints) {
  std::vector<std::string> columns = {"time"};
  for (const ScalarJoint& j : joints) columns.push_back("q:" + j.name);
  for (const ScalarJoint& j : joints) columns.push_back("qd:" + j.name);
  for (const char* c : {"ee:x", "ee:y", "ee:z", "E:kin", "E:spring", "E:gravity", "E:total"}) columns.push_back(c);
  return columns;
}

namespace {

Simulation::Energies Sample(Simulation& sim, int site, std::vector<double>& row) {
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  sim.UpdatePositionStage();
  const Simulation::Energies e = sim.ComputeEnergies();
  size_t c = 0;
  row[c++] = d->time;
  for (const ScalarJoint& j : sim.joints()) row[c++] = d->qpos[j.qpos_adr];
  for (const ScalarJoint& j : sim.joints()) row[c++] = d->qvel[j.dof_adr];
  for (int k = 0; k < 3; ++k) row[c++] = d->site_xpos[3 * site + k];
  row[c++] = e.kinetic;
  row[c++] = e.spring;
  row[c++] = e.gravity;
  row[c++] = e.kinetic + e.spring + e.gravity;
  (void)m;
  return e;
}

double Total(const Simulation::Energies& e) { return e.kinetic + e.spring + e.gravity; }

}  // namespace

RunResult RunScenario(const Scenario& s) {
  if (s.optimal_control) return RunOptimalControl(s);
  if (s.virtual_coupling) return RunVirtualCoupling(s);
  Simulation sim(s);
  const int site = RequireSite(sim.model(), s.record.site);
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
  for (long step = 1; step <= steps; ++step) {
    sim.Step();
    ThrowIfInterrupted(sim.time());
    std::string reason = sim.DivergenceReason();
    if (reason.empty() && step % steps_per_sample == 0) {
      const Simulation::Energies e = Sample(sim, site, row);
      result.recording.Append(row.data());
      reason = EnergyGrowthReason(Total(e), Total(e0), scale, s.divergence.energy_growth);
    }
    if (!reason.empty()) {
      result.diverged = true;
      result.reason = reason;
      result.stop_time = step * s.timestep;  // not sim.time(): a bad qacc made MuJoCo reset it
      break;
    }
  }
  if (!result.diverged) result.stop_time = sim.time();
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
