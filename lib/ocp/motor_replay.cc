// MuJoCo replay of a torque-controlled throw on the scenario's Simulation with its motor side.
#include "ocp/motor_replay.h"

#include <cmath>

#include "common/cancellation.h"
#include "common/errors.h"
#include "ocp/motor_dynamics.h"
#include "ocp/throw_energies.h"
#include "ocp/trajectory_rollout.h"
#include "sim/constraint_log.h"
#include "sim/recording_row.h"
#include "sim/simulation.h"

namespace xstiff {

std::vector<std::string> MotorReplayColumns(const mjModel* m, const std::vector<ScalarJoint>& joints) {
  std::vector<std::string> columns = ReplayColumns(m, joints);
  for (const char* prefix : {"thetad:", "tau:"}) {
    for (const ScalarJoint& j : joints) columns.push_back(prefix + j.name);
  }
  columns.push_back("E:motor");
  columns.push_back("P:motor");
  return columns;
}

MotorReplayOutcome ReplayMotorThrow(const Scenario& s, const ElasticJointModel& ocp_model, const ThrowProblem& problem,
                                    const Trajectory& traj) {
  XSTIFF_CHECK(problem.motor.has_value() && s.motors && s.motors->control == MotorControl::kTorque);
  Simulation sim(s);  // the prepared model with θ, θ̇ as activations; the spring anchored at θ
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const MotorSide* motor = sim.motor();
  XSTIFF_CHECK(motor != nullptr);
  const std::vector<ScalarJoint>& joints = sim.joints();
  const int n = static_cast<int>(joints.size());
  XSTIFF_CHECK(traj.x.cols() == 4 * n && traj.u.cols() == n);
  // the throw's motors are its joints in model order (MakeThrowProblem checks the law's order)
  for (int i = 0; i < n; ++i) XSTIFF_CHECK(s.motors->joints[i] == joints[i].name);
  const MotorSlots& slots = motor->params().slots;
  const int site = RequireSite(m, s.record.site);
  const MotorRow motor_row = MakeMotorRow(problem.motor->B, problem.K);

  // x(0) = [θ0, q0, 0, 0] of the solution: the springs balance gravity, everything at rest
  for (int i = 0; i < n; ++i) {
    d->act[slots.theta_act[i]] = traj.x(0, i);
    d->qpos[joints[i].qpos_adr] = traj.x(0, n + i);
    d->qvel[joints[i].dof_adr] = traj.x(0, 2 * n + i);
    d->act[slots.rate_act[i]] = traj.x(0, 3 * n + i);
    d->ctrl[slots.rate_actuator[i]] = 0;
  }

  MotorReplayOutcome result;
  ReplayOutcome& out = result.replay;
  out.recording = Recording(MotorReplayColumns(m, joints));
  out.warnings = sim.warnings();
  ElasticJointData ocp_data = MakeElasticJointData(ocp_model);
  std::vector<double> row(out.recording.columns().size());
  Eigen::VectorXd theta(n), q(n);
  auto sample = [&] {
    // position and velocity stages at the current state (a step leaves them at its first stage)
    sim.UpdatePositionStage();
    mj_comVel(m, d);
    theta = motor->Theta(d);
    for (int i = 0; i < n; ++i) q[i] = d->qpos[joints[i].qpos_adr];
    const RunEnergies energies = sim.ComputeEnergies();  // E:total includes ½θ̇ᵀBθ̇
    mjtNum vel[6];
    mj_objectVelocity(m, d, mjOBJ_SITE, site, vel, 0);
    const Eigen::VectorXd x_ocp = StateAt(ocp_model, ocp_data, traj, d->time, &motor_row);
    const Eigen::VectorXd u = ControlAt(traj, d->time);
    size_t c = FillRecordingRow(d, joints, site, energies, row.data());
    for (int i = 0; i < n; ++i) row[c++] = theta[i];
    for (int i = 0; i < n; ++i) row[c++] = u[i];
    row[c++] = mju_norm3(vel + 3);
    for (int i = 0; i < 2 * n; ++i) row[c++] = x_ocp[n + i];
    row[c++] = EeVelocity(ocp_model, ocp_data, x_ocp.data() + n, x_ocp.data() + 2 * n).norm();
    const Eigen::VectorXd e_cross = CrossCouplingEnergies(sim.spring().Stiffness(m, d), theta, q);
    for (int i = 0; i < n; ++i) row[c++] = e_cross[i];
    const Eigen::VectorXd e_link = LinkKineticEnergies(m, d);
    for (int b = 0; b < e_link.size(); ++b) row[c++] = e_link[b];
    const Eigen::VectorXd rate = motor->ThetaRate(d), tau = motor->Torque(d);
    for (int i = 0; i < n; ++i) row[c++] = rate[i];
    for (int i = 0; i < n; ++i) row[c++] = tau[i];
    row[c++] = energies.motor;
    row[c++] = motor->Power(d);
    XSTIFF_CHECK(c == row.size());
    out.recording.Append(row.data());
  };

  const double dt = m->opt.timestep;
  const long steps = std::lround(traj.time[traj.time.size() - 1] / dt);
  const long steps_per_sample = std::max(1L, std::lround(1.0 / (s.record.rate * dt)));
  out.recording.Reserve(static_cast<size_t>(steps / steps_per_sample + 1));
  sample();
  ConstraintLog constraints;
  for (long step = 1; step <= steps; ++step) {
    // τ = mean of the control over the step, as ReplayThrow holds u
    const double t0 = (step - 1) * dt;
    const Eigen::VectorXd tau_mean = ControlIntegral(traj, t0, t0 + dt) / dt;
    sim.SetMotorCommand(tau_mean);
    result.tau_peak = std::max(result.tau_peak, tau_mean.cwiseAbs().maxCoeff());
    sim.Step();
    // MuJoCo accumulates time; the step count is the exact clock
    d->time = step * dt;
    ThrowIfInterrupted(d->time);
    constraints.Observe(d, d->time);
    const std::string reason = DivergenceReason(m, d);
    if (!reason.empty()) {
      out.diverged = true;
      out.reason = constraints.WithActingBefore(m, reason, d->time, 10 * dt);
      break;
    }
    result.rate_peak = std::max(result.rate_peak, motor->ThetaRate(d).cwiseAbs().maxCoeff());
    if (step % steps_per_sample == 0) sample();
  }
  out.stop_time = d->time;
  out.constraints = constraints.Activity(m);
  out.x_final.resize(4 * n);
  out.x_final << motor->Theta(d), Eigen::VectorXd::Zero(2 * n), motor->ThetaRate(d);
  for (int i = 0; i < n; ++i) {
    out.x_final[n + i] = d->qpos[joints[i].qpos_adr];
    out.x_final[2 * n + i] = d->qvel[joints[i].dof_adr];
  }
  for (std::string& line : MujocoWarningLines(d)) out.warnings.push_back(std::move(line));
  return result;
}

std::map<std::string, double> MotorThrowMetrics(const MotorReplayOutcome& outcome) {
  return {{"motor_tau_peak", outcome.tau_peak}, {"motor_rate_peak", outcome.rate_peak}};
}

}  // namespace xstiff
