// Spong's motor side, Eq. (8)-(9) (issue 29): free motors conserve links + springs + motors for
// every constant law, and for K(q) the balance closes with the law's own work ½ δᵀ K̇ δ; the
// closed-form single frequency with B = β·M(q0); `control: ideal` is the run without motors;
// a throw's optimum through the velocity loop converges at first order in ε = 1/K_P.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/rigid_body.h"
#include "ocp/run_optimal_control.h"
#include "run/variant_outcome.h"
#include "scenario_fixture.h"
#include "sim/free_run.h"
#include "sim/timestep_advice.h"
#include "stiffness/stiffness_builder.h"
#include "scenario/scenario_model.h"

namespace xstiff {
namespace {

class Motors : public test::DoublePendulumScenario {
 protected:
  Motors() : DoublePendulumScenario("motors") {}
};

double MaxRelativeDrift(const Recording& rec) {
  const Eigen::VectorXd e = rec.Column("E:total");
  return (e.array() - e[0]).abs().maxCoeff() / std::abs(e[0]);
}

// Free motors do no work (τ = 0) and a constant K is a potential: the 2n-DoF system conserves
// E:total = links + springs + motors. The bound is RK4's own loss on the fastest mode of the
// 2n system over the run (timestep_advice.h Rk4EnergyLoss), ×10 since only part of the energy
// is in that mode and rounding adds ~1e-12 a step.
TEST_F(Motors, FreeMotorsConserveLinksSpringsAndMotorsForEveryConstantLaw) {
  for (const std::string law : {"{law: diagonal, k: 50}", "{law: scaled_inertia, lambda: 50, mode: fixed}",
                                "{law: matrix, K: [[60, 5], [5, 20]]}",
                                "{law: uncoupled_twin, lambda: 50, match: diagonal}"}) {
    SCOPED_TRACE(law);
    const Scenario s = Load("duration: 5\ngravity: true\ninitial: {q: [0.4, -0.3], qd: [2, -1]}\nstiffness: " + law +
                            "\nmotors: {control: free, inertia: [[0.08, 0.01], [0.01, 0.05]], theta_rate: [0.5, -1]}\n")
                           .variants[0];
    const RunResult run = RunFreeSimulation(s);
    ASSERT_FALSE(run.diverged()) << run.reason;
    const BuiltStiffness built = BuildStiffness(PreparedModelOf(s)->get(), s.stiffness, s.initial.q);
    const double omega = HighestMotorModeFrequency(built, *s.motors);
    const double bound = 10 * Rk4EnergyLoss(omega, s.timestep, s.duration / s.timestep) + 1e-9;
    EXPECT_LT(MaxRelativeDrift(run.recording), bound) << "omega_max " << omega;
    // the motors' energy is in the total: without it the balance is off by E:motor
    const Eigen::VectorXd motor = run.recording.Column("E:motor");
    EXPECT_GT(motor.maxCoeff(), 1e-3);
    const Eigen::VectorXd sum = run.recording.Column("E:kin") + run.recording.Column("E:spring") +
                                run.recording.Column("E:gravity") + motor;
    EXPECT_LT((sum - run.recording.Column("E:total")).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// K(q) = λ·M(q) is not a potential: d/dt(E_links + E_springs + E_motors) = ½ δᵀ K̇ δ, δ = q − θ
// (the springs' energy changes with the configuration; the power terms ±q̇ᵀKδ, ±θ̇ᵀKδ cancel).
// K̇ from central differences of K(q(t)) over the 1 kHz samples and the trapezoid rule both
// err by O(h²) ≈ 1e-6 of the terms: the residual is bounded at 1e-5 of the energy.
TEST_F(Motors, ConfigurationDependentLawClosesTheBalanceWithItsOwnWork) {
  const Scenario s = Load("duration: 2\ngravity: false\ninitial: {q: [0.4, -0.3], qd: [2, -1]}\n"
                          "stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}\n"
                          "motors: {control: free, inertia: 0.05}\n")
                         .variants[0];
  const RunResult run = RunFreeSimulation(s);
  ASSERT_FALSE(run.diverged()) << run.reason;
  const Recording& rec = run.recording;
  const mjModel* m = PreparedModelOf(s)->get();
  const DataPtr d = MakeData(m);
  const size_t rows = rec.rows();
  std::vector<Eigen::MatrixXd> K(rows);
  std::vector<Eigen::Vector2d> delta(rows);
  for (size_t r = 0; r < rows; ++r) {
    const Eigen::Vector2d q(rec.at(r, rec.Find("q:joint1")), rec.at(r, rec.Find("q:joint2")));
    const Eigen::Vector2d theta(rec.at(r, rec.Find("theta:joint1")), rec.at(r, rec.Find("theta:joint2")));
    K[r] = 50 * MassMatrix(m, d.get(), q);
    delta[r] = q - theta;
  }
  const double h = 1.0 / s.record.rate;
  double work = 0, worst = 0;
  const Eigen::VectorXd e = rec.Column("E:total");
  auto power = [&](size_t r) { return 0.5 * delta[r].dot((K[r + 1] - K[r - 1]) / (2 * h) * delta[r]); };
  for (size_t r = 2; r + 1 < rows; ++r) {
    work += 0.5 * h * (power(r - 1) + power(r));
    worst = std::max(worst, std::abs(e[r] - e[1] - work) / e[0]);
  }
  EXPECT_LT(worst, 1e-5);
  // and it is not conserved without that term: the test can fail
  EXPECT_GT(MaxRelativeDrift(rec), 100 * worst);
}

// K = λ·M(q0), B = β·M(q0): every non-zero mode of the 2n system has ω² = λ(1 + 1/β), so the
// links oscillate at √150 = 12.247 rad/s (λ = 50, β = 0.5); the fit resolves 1e-3 at 20 s.
TEST_F(Motors, ScaledMotorInertiaKeepsOneFrequencyAtTheClosedForm) {
  const VariantOutcome o = RunVariant(Load("duration: 20\ngravity: false\ninitial: {q: [0, 0], qd: [0.3, -0.2]}\n"
                                           "stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\n"
                                           "motors: {control: free, inertia: {beta: 0.5}, theta_rate: [-0.6, 0.4]}\n")
                                          .variants[0]);
  const double closed_form = std::sqrt(50 * (1 + 1 / 0.5));
  EXPECT_NEAR(o.metrics.at("omega:joint1"), closed_form, 1e-3 * closed_form);
  EXPECT_NEAR(o.metrics.at("omega:joint2"), closed_form, 1e-3 * closed_form);
  EXPECT_LT(o.metrics.at("freq_spread"), 1e-3);
}

// `control: ideal` is today's model: the same recording, bit for bit, as no section.
TEST_F(Motors, IdealMotorsAreTheRunWithoutTheSection) {
  const std::string base = "duration: 1\ninitial: {q: [0.4, -0.3]}\nstiffness: {law: diagonal, k: 50}\n";
  const RunResult without = RunFreeSimulation(Load(base).variants[0]);
  const RunResult ideal = RunFreeSimulation(Load(base + "motors: {control: ideal}\n").variants[0]);
  ASSERT_EQ(without.recording.columns(), ideal.recording.columns());
  for (size_t r = 0; r < without.recording.rows(); ++r) {
    for (size_t c = 0; c < without.recording.columns().size(); ++c) {
      ASSERT_EQ(without.recording.at(r, c), ideal.recording.at(r, c));
    }
  }
}

// The loop obeys Eq. (11) and Eq. (9) in the recording: τ = K_P(θ̇_d − θ̇) with the profile's
// θ̇_d, and with the links held far away by a stiff loop the motor settles at θ̇_d up to the
// spring's load over K_P.
TEST_F(Motors, VelocityLoopFollowsItsProfile) {
  const Scenario s = Load("duration: 2\ngravity: false\ninitial: {q: [0, 0]}\nstiffness: {law: diagonal, k: 50}\n"
                          "motors: {control: velocity_loop, inertia: 0.1, kp: 200, profile: [[0, 1, -0.5]]}\n")
                         .variants[0];
  const RunResult run = RunFreeSimulation(s);
  ASSERT_FALSE(run.diverged());
  const Recording& rec = run.recording;
  for (size_t r = 1; r < rec.rows(); r += 97) {
    EXPECT_NEAR(rec.at(r, rec.Find("tau:joint1")), 200 * (1 - rec.at(r, rec.Find("thetad:joint1"))), 1e-9);
    EXPECT_NEAR(rec.at(r, rec.Find("tau:joint2")), 200 * (-0.5 - rec.at(r, rec.Find("thetad:joint2"))), 1e-9);
  }
  const size_t last = rec.rows() - 1;
  const double spring_load = 50 * std::abs(rec.at(last, rec.Find("theta:joint1")) - rec.at(last, rec.Find("q:joint1")));
  EXPECT_LT(std::abs(rec.at(last, rec.Find("thetad:joint1")) - 1), 2 * spring_load / 200 + 1e-3);
}

// Driven motors do work: E(t) − E(0) = W(t), the motors' work ∫θ̇ᵀτ dt that MuJoCo integrates
// with the state (W:motor), for a constant K. RK4's error on the balance is of the order of
// its energy drift on a passive run (≈1e-9 here): bounded at 1e-7 of the energy moved.
TEST_F(Motors, DrivenMotorsEnergyBalanceClosesWithTheirWork) {
  for (const std::string control : {"{control: velocity_loop, inertia: 0.05, kp: 5, profile: [[0, 0, 0], [1, 1, -1]]}",
                                    "{control: torque, inertia: [[0.08, 0.01], [0.01, 0.05]], profile: [[0, 1, 0], [2, -1, 0.5]]}"}) {
    SCOPED_TRACE(control);
    const Scenario s = Load("duration: 3\ngravity: true\ninitial: {q: [0.4, -0.3], qd: [2, -1]}\n"
                            "stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\nmotors: " + control + "\n")
                           .variants[0];
    const RunResult run = RunFreeSimulation(s);
    ASSERT_FALSE(run.diverged()) << run.reason;
    const Eigen::VectorXd e = run.recording.Column("E:total"), w = run.recording.Column("W:motor");
    const Eigen::ArrayXd residual = (e.array() - e[0] - w.array()).abs();
    const double moved = w.cwiseAbs().maxCoeff();
    EXPECT_GT(moved, 0.1);  // the motors did work: the balance is not trivially zero
    EXPECT_LT(residual.maxCoeff(), 1e-7 * std::max(moved, std::abs(e[0])));
  }
}

// The singular-perturbation check on a small Fig. 10 problem (N = 30, one start): the speed's
// error against the ideal replay falls as ε¹ (Tikhonov: the slow states differ by O(ε)); the
// initial step from rest to u(0) needs τ = K_P·|u(0)| at once.
TEST_F(Motors, ThrowThroughTheLoopConvergesAtFirstOrder) {
  const Scenario s = Load("timestep: 0.001\ngravity: true\ninitial: {q: [0, 0]}\n"
                          "optimal_control: {T: 1.0, N: 30, theta_dot_max: 2.0, objective: speed, multistart: 1}\n"
                          "stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\n"
                          "motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [300, 1000, 3000]}\n")
                         .variants[0];
  const RunResult run = RunOptimalControl(s);
  ASSERT_FALSE(run.diverged()) << run.reason;
  ASSERT_EQ(run.tables.count("loop_sweep"), 1u);
  const Recording& t = run.tables.at("loop_sweep");
  const Eigen::VectorXd error = t.Column("speed_error");
  EXPECT_GT(error[0], error[1]);
  EXPECT_GT(error[1], error[2]);
  EXPECT_NEAR(run.extra_metrics.at("loop_convergence_rate"), 1.0, 0.2);
  EXPECT_GE(t.Column("tau_peak")[2], 3000 * 2 * (1 - 1e-3));  // the bang-bang u starts at ±θ̇_max = ±2
}

}  // namespace
}  // namespace xstiff
