// One scenario variant stepping in MuJoCo: the model as the scenario configures it, its data,
// the passive forces (stiffness plugin, bias cancellation) bound around every step; and what
// every run kind checks on it (divergence, energy growth). The free-run loop is free_run.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "scenario/scenario.h"
#include "scenario/scenario_model.h"
#include "stiffness/passive_dispatch.h"
#include "stiffness/motor_side.h"
#include "stiffness/spring_force.h"
#include "sim/recording_row.h"

namespace xstiff {

class Simulation {
 public:
  // on the scenario's prepared model (scenario_model.h PreparedModelOf); throws InputError like the loader
  explicit Simulation(const Scenario& s);
  Simulation(const Scenario& s, std::shared_ptr<const PreparedModel> model);

  void Step();           // one mj_step with this simulation's forces bound
  void Forward();        // mj_forward with the forces bound
  double time() const { return d_->time; }
  const mjModel* model() const { return m_.get(); }
  mjData* data() { return d_.get(); }
  const SpringForce& spring() const { return *spring_; }
  // the motor side (`motors:` with a state, Eq. 9), or nullptr for ideal motors
  const MotorSide* motor() const { return motor_; }
  // with a driven motor side: sets each motor's command (τ or θ̇_d) for the next step
  void SetMotorCommand(const Eigen::VectorXd& command);
  const std::vector<ScalarJoint>& joints() const { return joints_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Energies at the current state; valid after UpdatePositionStage().
  using Energies = RunEnergies;
  // Recomputes positions, site poses and M(q) for the current qpos (after a step these are
  // left from the step's first stage).
  void UpdatePositionStage();
  Energies ComputeEnergies();

  // Non-empty if the state is no longer finite or MuJoCo flagged a bad acceleration.
  std::string DivergenceReason() const;

 private:
  std::shared_ptr<const PreparedModel> prepared_;
  std::shared_ptr<const mjModel> m_;  // prepared_->model
  DataPtr d_;
  std::vector<ScalarJoint> joints_;
  SpringForce* spring_ = nullptr;  // owned by forces_
  MotorSide* motor_ = nullptr;     // owned by forces_; nullptr for ideal motors
  std::unique_ptr<PassiveForceSet> forces_;
  std::vector<std::string> warnings_;
};

// One line per MuJoCo warning raised in d ("MuJoCo warning type 3 raised 12 times"), for a
// replay's warnings.
std::vector<std::string> MujocoWarningLines(const mjData* d);

// Why a state can no longer be trusted: non-finite positions or velocities, or MuJoCo's
// bad-acceleration warning (it resets the state); "" while the run is healthy.
std::string DivergenceReason(const mjModel* m, const mjData* d);

// The energy a passive run may trade (J): E_kin(0) + |E_spring(0)| + m_total·|g|·2·extent, at
// least 1e-9 J (scenario.h, DivergenceSpec).
double EnergyScale(const mjModel* m, const Simulation::Energies& e0);

// Non-empty if E − E(0) exceeds energy_growth × scale (energy_growth 0: never): the reason.
std::string EnergyGrowthReason(double e_total, double e0_total, double scale, double energy_growth);

}  // namespace xstiff
