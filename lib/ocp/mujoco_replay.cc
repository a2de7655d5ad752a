// MuJoCo replay of a collocated throw on its prepared model (with the motors): the stepping loop, the samples.
#include "ocp/mujoco_replay.h"

#include <algorithm>
#include <cmath>

#include "common/cancellation.h"
#include "common/errors.h"
#include "ocp/throw_energies.h"
#include "ocp/trajectory_rollout.h"
#include "ocp/vsa_dynamics.h"
#include "ocp/vsa_spring.h"
#include "scenario/scenario_model.h"
#include "sim/constraint_log.h"
#include "sim/recording_row.h"
#include "sim/simulation.h"
#include "sim/timestep_advice.h"
#include "stiffness/motor_side.h"
#include "stiffness/passive_dispatch.h"
#include "stiffness/spring_force.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {

std::vector<int> MotorActAddresses(const mjModel* m, const std::vector<ScalarJoint>& joints) {
  std::vector<int> adr;
  for (const ScalarJoint& j : joints) {
    const int id = mj_name2id(m, mjOBJ_ACTUATOR, MotorActuatorName(j.name).c_str());
    XSTIFF_CHECK(id >= 0 && m->actuator_dyntype[id] == mjDYN_INTEGRATOR);
    // MuJoCo 2.2.2 keeps the stateful actuators last: actuator i owns act[i − (nu − na)]
    adr.push_back(id - (m->nu - m->na));
  }
  return adr;
}

std::vector<std::string> ReplayColumns(const mjModel* m, const std::vector<ScalarJoint>& joints, bool motor_side,
                                       int vsa_states) {
  std::vector<std::string> columns = RecordingColumns(joints);
  for (const char* prefix : {"theta:", "u:"}) {
    for (const ScalarJoint& j : joints) columns.push_back(prefix + j.name);
  }
  columns.push_back("ee:speed");
  for (const char* prefix : {"ocp:q:", "ocp:qd:"}) {
    for (const ScalarJoint& j : joints) columns.push_back(prefix + j.name);
  }
  columns.push_back("ocp:ee:speed");
  for (const ScalarJoint& j : joints) columns.push_back("E_cross:" + j.name);
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    columns.push_back("E:kin:" + (name ? std::string(name) : "body" + std::to_string(b)));
  }
  if (motor_side) {
    for (const char* prefix : {"thetad:", "tau:"}) {
      for (const ScalarJoint& j : joints) columns.push_back(prefix + j.name);
    }
    columns.push_back("E:motor");
    columns.push_back("P:motor");
    columns.push_back("W:motor");
  }
  for (int j = 0; j < vsa_states; ++j) columns.push_back("vsa:s" + std::to_string(j));
  if (vsa_states > 0) columns.push_back("P:stiffness");
  return columns;
}

namespace {

// the replay on the scenario's prepared model; `motors` null: ideal motors (θ̇ = u, θ in the
// integrator activations), else the loop on the motor side's activations
ReplayOutcome Replay(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                     const LoopMotors* motors, int substeps);

}  // namespace

int LoopSubsteps(const Scenario& s, double kp) {
  XSTIFF_CHECK(s.motor_side());
  BuiltStiffness built = BuildStiffness(PreparedModelOf(s)->get(), s.stiffness, s.initial.q);
  // a variable stiffness: its stiffest K, s = s_max, has the fastest spring mode of the throw
  if (const std::optional<VsaOcp> vsa = VsaOfScenario(s, PreparedModelOf(s)->get(), built.K_ref)) {
    built.K_ref = vsa->K(vsa->s_max.data());
  }
  MotorsSpec motors = *s.motors;
  if (kp > 0) motors.kp.assign(motors.joints.size(), kp);
  // RK4 on a real pole p: the per-step error of the fast state is about (p·h)⁵/120, below 1e-5
  // at p·h = 0.25, so the boundary layer is resolved
  const double p = HighestMotorModeFrequency(built, motors);
  return std::max(1, static_cast<int>(std::ceil(s.timestep * p / 0.25)));
}

ReplayOutcome ReplayThrow(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj) {
  if (!s.motor_side()) return Replay(s, ocp_model, traj, nullptr, 1);
  XSTIFF_CHECK(s.motors->control == MotorControl::kVelocityLoop);  // the loader allows no other on a throw yet
  const LoopMotors loop{s.motors->inertia, Eigen::VectorXd::Map(s.motors->kp.data(), static_cast<int>(s.motors->kp.size()))};
  return Replay(s, ocp_model, traj, &loop, LoopSubsteps(s, 0));
}

ReplayOutcome ReplayThrowThroughLoop(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                                     const LoopMotors& motors, int substeps) {
  XSTIFF_CHECK(s.motor_side() && substeps >= 1);
  return Replay(s, ocp_model, traj, &motors, substeps);
}

namespace {

ReplayOutcome Replay(const Scenario& s, const ElasticJointModel& ocp_model, const Trajectory& traj,
                     const LoopMotors* motors, int substeps) {
  const std::shared_ptr<const PreparedModel> model = PreparedModelOf(s);  // a throw's: with the motors
  // a finer step than the scenario's on a copy of the model (the prepared one is read-only)
  ModelPtr finer;
  if (substeps > 1) {
    finer.reset(mj_copyModel(nullptr, model->get()));
    finer->opt.timestep = model->get()->opt.timestep / substeps;
  }
  const mjModel* m = substeps > 1 ? finer.get() : model->get();
  const DataPtr data = MakeData(m);
  mjData* d = data.get();
  const std::vector<ScalarJoint> joints = ScalarJoints(m);
  const int n = static_cast<int>(joints.size());
  const int site = RequireSite(m, s.record.site);

  // the core stiffness plugin, its anchor the motor positions θ in d->act
  BuiltStiffness built = BuildStiffness(m, s.stiffness, s.initial.q);
  std::vector<std::string> names;
  for (const ScalarJoint& j : joints) names.push_back(j.name);
  const MotorSlots slots = motors ? FindMotorSlots(m, names) : MotorSlots{};
  const std::vector<int> act_adr = motors ? slots.theta_act : MotorActAddresses(m, joints);
  // a variable stiffness (vsa_spring.h): K(s(t)) at every RK4 stage instead of the law's K
  const std::optional<VsaOcp> vsa = VsaOfScenario(s, m, built.K_ref);
  const int ns = vsa ? vsa->ns() : 0;
  auto spring_owned = std::make_unique<SpringForce>(m, built.joints, std::move(built.law),
                                                    SpringAnchor{built.q_ref, act_adr});
  const SpringForce* spring = spring_owned.get();
  PassiveForceSet forces(m, d);
  const MotorSide* motor = nullptr;
  const VsaSpring* vsa_spring = nullptr;
  // the spring: K(s(t)) of a variable stiffness, else the law's (kept for its checks only then)
  const Eigen::VectorXd* link_torque = &spring_owned->last_torque();
  if (vsa) {
    auto owned = std::make_unique<VsaSpring>(*vsa, traj, joints, act_adr);
    vsa_spring = owned.get();
    link_torque = &owned->last_torque();
    forces.Push(std::move(owned));
  } else {
    forces.Push(std::move(spring_owned));
  }
  if (motors) {
    // after the spring: the motor side reads the stage's link torque, fixed K or K(s(t))
    auto motor_owned =
        std::make_unique<MotorSide>(MotorSideParams{motors->B, MotorControl::kVelocityLoop, motors->kp, slots}, *link_torque);
    motor = motor_owned.get();
    forces.Push(std::move(motor_owned));
  }

  // x(0) = [θ0, q0, 0] of the solution; a motor side's θ̇(0) = 0 (LoopMotors)
  for (int i = 0; i < n; ++i) {
    d->act[act_adr[i]] = traj.x(0, i);
    d->qpos[joints[i].qpos_adr] = traj.x(0, n + i);
    d->qvel[joints[i].dof_adr] = traj.x(0, 2 * n + i);
    if (motor) d->act[slots.rate_act[i]] = 0;
  }
  if (motor) d->act[slots.work_act] = 0;

  ReplayOutcome out;
  out.recording = Recording(ReplayColumns(m, joints, motor != nullptr, ns));
  out.warnings = built.warnings;
  ElasticJointData ocp_data = MakeElasticJointData(ocp_model);
  std::vector<double> row(out.recording.columns().size());
  Eigen::VectorXd theta(n), q(n);

  auto sample = [&] {
    // position and velocity stages at the current state (a step leaves them at its first stage)
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_comVel(m, d);
    for (int i = 0; i < n; ++i) {
      theta[i] = d->act[act_adr[i]];
      q[i] = d->qpos[joints[i].qpos_adr];
    }
    RunEnergies energies = ComputeRunEnergies(m, d, vsa_spring ? vsa_spring->Energy(d) : spring->Energy(m, d));
    if (motor) energies.motor = motor->KineticEnergy(d);
    mjtNum vel[6];
    mj_objectVelocity(m, d, mjOBJ_SITE, site, vel, 0);
    const Eigen::VectorXd x_ocp = StateAt(ocp_model, ocp_data, traj, d->time, nullptr, vsa ? &*vsa : nullptr);
    const Eigen::VectorXd u = ControlAt(traj, d->time);

    size_t c = FillRecordingRow(d, joints, site, energies, row.data());
    for (int i = 0; i < n; ++i) row[c++] = theta[i];
    for (int i = 0; i < n; ++i) row[c++] = u[i];
    row[c++] = mju_norm3(vel + 3);
    for (int i = 0; i < 2 * n; ++i) row[c++] = x_ocp[n + i];
    row[c++] = EeVelocity(ocp_model, ocp_data, x_ocp.data() + n, x_ocp.data() + 2 * n).norm();
    const Eigen::VectorXd e_cross =
        CrossCouplingEnergies(vsa_spring ? vsa_spring->Stiffness(d) : spring->Stiffness(m, d), theta, q);
    for (int i = 0; i < n; ++i) row[c++] = e_cross[i];
    const Eigen::VectorXd e_link = LinkKineticEnergies(m, d);
    for (int b = 0; b < e_link.size(); ++b) row[c++] = e_link[b];
    if (motor) {
      // the command in ctrl is the last step's; τ at this state is the loop's for that command
      for (const Eigen::VectorXd& v : {motor->ThetaRate(d), motor->Torque(d)}) {
        for (int i = 0; i < n; ++i) row[c++] = v[i];
      }
      row[c++] = energies.motor;
      row[c++] = motor->Power(d);
      row[c++] = motor->Work(d);
    }
    if (vsa_spring) {
      const Eigen::VectorXd s_now = vsa_spring->S(d->time);
      for (int j = 0; j < ns; ++j) row[c++] = s_now[j];
      row[c++] = vsa_spring->Power(d);
    }
    XSTIFF_CHECK(c == row.size());
    out.recording.Append(row.data());
  };

  const double dt = m->opt.timestep;
  // the scenario's steps, each split in substeps: the same clock and samples at any split
  const double scenario_dt = dt * substeps;
  const long steps = std::lround(traj.time[traj.time.size() - 1] / scenario_dt) * substeps;
  const long steps_per_sample = std::max(1L, std::lround(1.0 / (s.record.rate * scenario_dt))) * substeps;
  out.recording.Reserve(static_cast<size_t>(steps / steps_per_sample + 1));
  if (motor) {  // the command of the first step, so that the first sample shows τ(0)
    const Eigen::VectorXd u_mean = ControlIntegral(traj, 0, dt) / dt;
    for (int i = 0; i < n; ++i) d->ctrl[slots.rate_actuator[i]] = u_mean[i];
  }
  sample();
  ConstraintLog constraints;
  for (long step = 1; step <= steps; ++step) {
    // ctrl = mean of u over the step: θ is exact at the step's end (ideal motors); the loop's
    // θ̇_d (a motor side) is the same mean
    const double t0 = (step - 1) * dt;
    const Eigen::VectorXd u_mean = ControlIntegral(traj, t0, t0 + dt) / dt;
    for (int i = 0; i < n; ++i) d->ctrl[motor ? slots.rate_actuator[i] : m->nu - n + i] = u_mean[i];
    {
      ScopedPassiveBinding bind(forces);
      mj_step(m, d);
    }
    // MuJoCo accumulates time; the step count is the exact clock
    d->time = step * dt;
    ThrowIfInterrupted(d->time);
    constraints.Observe(d, d->time);
    const std::string reason = DivergenceReason(m, d);
    if (!reason.empty()) {
      out.diverged = true;
      out.reason = constraints.WithActingBefore(m, reason, d->time, 10 * scenario_dt);
      break;
    }
    if (step % steps_per_sample == 0) sample();
  }
  out.stop_time = d->time;
  out.constraints = constraints.Activity(m);
  out.x_final.resize(3 * n);
  for (int i = 0; i < n; ++i) {
    out.x_final[i] = d->act[act_adr[i]];
    out.x_final[n + i] = d->qpos[joints[i].qpos_adr];
    out.x_final[2 * n + i] = d->qvel[joints[i].dof_adr];
  }
  for (std::string& line : MujocoWarningLines(d)) out.warnings.push_back(std::move(line));
  return out;
}

}  // namespace

}  // namespace xstiff
