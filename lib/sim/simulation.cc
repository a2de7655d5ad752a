#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "common/errors.h"
#include "sim/timestep_advice.h"
#include "stiffness/bias_cancellation.h"
#include "stiffness/stiffness_builder.h"
#include "scenario/scenario_model.h"

namespace xstiff {

Simulation::Simulation(const Scenario& s) : Simulation(s, PreparedModelOf(s)) {}

Simulation::Simulation(const Scenario& s, std::shared_ptr<const PreparedModel> model)
    : prepared_(std::move(model)), m_(prepared_->model) {
  d_ = MakeData(m_.get());
  joints_ = ScalarJoints(m_.get());
  XSTIFF_CHECK(static_cast<int>(s.initial.q.size()) == m_->nq && static_cast<int>(s.initial.qd.size()) == m_->nv);
  mju_copy(d_->qpos, s.initial.q.data(), m_->nq);
  mju_copy(d_->qvel, s.initial.qd.data(), m_->nv);

  BuiltStiffness built = BuildStiffness(m_.get(), s.stiffness, s.initial.q, s.initial.qd);
  warnings_ = built.warnings;
  const double omega_max = s.motor_side() ? HighestMotorModeFrequency(built, *s.motors) : HighestModeFrequency(built);
  const std::string advice = TimestepAdvice(omega_max, m_->opt.timestep, s.duration, s.integrator);
  if (!advice.empty()) warnings_.push_back(advice);
  forces_ = std::make_unique<PassiveForceSet>(m_.get(), d_.get());
  if (s.motor_side()) {
    // Eq. (8)-(9): the spring between link q and motor θ; θ(0) = q_ref, the spring's rest
    const MotorsSpec& motors = *s.motors;
    MotorSideParams params{motors.inertia, motors.control, Eigen::VectorXd(), FindMotorSlots(m_.get(), motors.joints)};
    if (!motors.kp.empty()) params.kp = Eigen::VectorXd::Map(motors.kp.data(), static_cast<int>(motors.kp.size()));
    for (size_t i = 0; i < motors.joints.size(); ++i) {
      d_->act[params.slots.theta_act[i]] = built.q_ref[static_cast<int>(i)];
      d_->act[params.slots.rate_act[i]] = motors.theta_rate.empty() ? 0 : motors.theta_rate[i];
    }
    const Eigen::VectorXd q_ref = built.q_ref;
    auto spring = std::make_unique<SpringForce>(m_.get(), std::move(built.joints), std::move(built.law),
                                                SpringAnchor{q_ref, params.slots.theta_act});
    spring_ = spring.get();
    auto motor = std::make_unique<MotorSide>(std::move(params), spring->last_torque());
    motor_ = motor.get();
    forces_->Push(std::move(spring));
    forces_->Push(std::move(motor));  // after the spring: it reads the stage's link torque
  } else {
    auto spring = MakeSpringForce(m_.get(), std::move(built));
    spring_ = spring.get();
    forces_->Push(std::move(spring));
  }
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
  Energies e = ComputeRunEnergies(m_.get(), d_.get(), spring_->Energy(m_.get(), d_.get()));
  if (motor_) e.motor = motor_->KineticEnergy(d_.get());
  return e;
}

void Simulation::SetMotorCommand(const Eigen::VectorXd& command) {
  XSTIFF_CHECK(motor_ != nullptr && command.size() == static_cast<int>(motor_->params().slots.rate_actuator.size()));
  for (int i = 0; i < command.size(); ++i) d_->ctrl[motor_->params().slots.rate_actuator[i]] = command[i];
}

std::vector<std::string> MujocoWarningLines(const mjData* d) {
  std::vector<std::string> lines;
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number > 0) {
      lines.push_back("MuJoCo warning type " + std::to_string(w) + " raised " + std::to_string(d->warning[w].number) +
                      " times");
    }
  }
  return lines;
}

std::string DivergenceReason(const mjModel* m, const mjData* d) {
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return "non-finite joint position";
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return "non-finite joint velocity";
  }
  // MuJoCo resets the state when it finds a bad value (mj_checkPos/Vel/Acc): the run goes on
  // from qpos0 at rest, finite and wrong, so each of these warnings is a divergence
  if (d->warning[mjWARN_BADQPOS].number > 0) return "MuJoCo: NaN, Inf or huge value in qpos (state was reset)";
  if (d->warning[mjWARN_BADQVEL].number > 0) return "MuJoCo: NaN, Inf or huge value in qvel (state was reset)";
  if (d->warning[mjWARN_BADQACC].number > 0) return "MuJoCo: NaN, Inf or huge value in qacc (state was reset)";
  if (d->warning[mjWARN_BADCTRL].number > 0) return "MuJoCo: NaN, Inf or huge value in ctrl (state was reset)";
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

}  // namespace xstiff
