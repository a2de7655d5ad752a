// One scenario variant stepping in MuJoCo: the model as the scenario configures it, its data,
// the passive forces (stiffness plugin, bias cancellation) bound around every step.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "record/recording.h"
#include "scenario/scenario.h"
#include "stiffness/passive_dispatch.h"
#include "stiffness/spring_force.h"

namespace xstiff {

class Simulation {
 public:
  explicit Simulation(const Scenario& s);  // throws InputError like the loader

  void Step();           // one mj_step with this simulation's forces bound
  void Forward();        // mj_forward with the forces bound
  double time() const { return d_->time; }
  const mjModel* model() const { return m_.get(); }
  mjData* data() { return d_.get(); }
  const SpringForce& spring() const { return *spring_; }
  const std::vector<ScalarJoint>& joints() const { return joints_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Energies at the current state; valid after UpdatePositionStage().
  struct Energies {
    double kinetic = 0;   // ½ q̇ᵀ M q̇, J
    double spring = 0;    // ½ δᵀ K(q) δ, J (a potential only for constant K)
    double gravity = 0;   // MuJoCo's potential energy, J
  };
  // Recomputes positions, site poses and M(q) for the current qpos (after a step these are
  // left from the step's first stage).
  void UpdatePositionStage();
  Energies ComputeEnergies();

  // Non-empty if the state is no longer finite or MuJoCo flagged a bad acceleration.
  std::string DivergenceReason() const;

 private:
  ModelPtr m_;
  DataPtr d_;
  std::vector<ScalarJoint> joints_;
  SpringForce* spring_ = nullptr;  // owned by forces_
  std::unique_ptr<PassiveForceSet> forces_;
  std::vector<std::string> warnings_;
};

// Why a state can no longer be trusted: non-finite positions or velocities, or MuJoCo's
// bad-acceleration warning (it resets the state); "" while the run is healthy.
std::string DivergenceReason(const mjModel* m, const mjData* d);

struct RunResult {
  Recording recording;
  bool diverged = false;      // stopped early: no complete, trustworthy motion
  bool solver_failed = false; // ... because the optimiser failed (diverged is set too); status "solver_failed"
  double stop_time = 0;      // s, simulated time reached
  std::string reason;        // why the run stopped early
  std::vector<std::string> warnings;
  // metrics only a kind of run can compute (solver status, throw speed, tracking error),
  // merged into the run's metrics and checked by the same expectations
  std::map<std::string, double> extra_metrics;
};

// The energy a passive run may trade (J): E_kin(0) + |E_spring(0)| + m_total·|g|·2·extent, at
// least 1e-9 J (scenario.h, DivergenceSpec).
double EnergyScale(const mjModel* m, const Simulation::Energies& e0);

// Non-empty if E − E(0) exceeds energy_growth × scale (energy_growth 0: never): the reason.
std::string EnergyGrowthReason(double e_total, double e0_total, double scale, double energy_growth);

// Recording columns: time, q:<joint>…, qd:<joint>…, ee:x|y|z, E:kin, E:spring, E:gravity, E:total.
std::vector<std::string> RecordingColumns(const std::vector<ScalarJoint>& joints);

RunResult RunScenario(const Scenario& s);

}  // namespace xstiff
