// Physics of whole runs: harmonic motion under Eq. (1), modal frequencies, energy, threads.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "run/run_kinds.h"
#include "dynamics/modes.h"
#include "dynamics/rigid_body.h"
#include "metrics/single_frequency.h"
#include "scenario/scenario_model.h"
#include "sim/simulation.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_builder.h"
#include "test_support.h"

namespace xstiff {
namespace {

Scenario PendulumScenario(const std::string& law, double lambda) {
  Scenario s;
  s.name = "test";
  s.model = test::SourcePath("models/double_pendulum.xml");
  s.duration = 5;
  s.timestep = 0.001;
  s.gravity = false;
  s.initial.q = {0, 0};
  s.initial.qd = {3, -2};
  s.stiffness.law = law;
  if (law == "scaled_inertia") s.stiffness.params = ScaledInertiaParams{lambda};
  if (law == "diagonal") s.stiffness.params = DiagonalParams{{lambda}};
  return s;
}

// Coupled, configuration mode, bias cancelled, no gravity: q̈ = −λ(q − q0) for every joint, so
// q(t) = q0 + q̇0/ω sin ωt with ω = √λ; after 10 periods the state returns to the start.
TEST(Simulation, CoupledConfigurationModeIsHarmonicAtSqrtLambda) {
  const double lambda = 50, omega = std::sqrt(lambda);
  Scenario s = PendulumScenario("scaled_inertia", lambda);
  s.stiffness.params.As<ScaledInertiaParams>()->mode = StiffnessMode::kConfiguration;
  s.cancel_bias = true;
  const double period = 2 * M_PI / omega;
  s.duration = 10 * period;
  s.timestep = s.duration / std::round(s.duration / 0.001);  // 10 periods in whole 1 ms-ish steps
  s.record.rate = 1 / s.timestep;
  const RunResult r = RunScenario(s);
  ASSERT_FALSE(r.diverged()) << r.reason;
  double worst = 0;
  const Eigen::VectorXd t = r.recording.Column("time");
  for (int j = 0; j < 2; ++j) {
    const std::string name = "joint" + std::to_string(j + 1);
    const Eigen::VectorXd q = r.recording.Column("q:" + name);
    for (int i = 0; i < t.size(); ++i) {
      worst = std::max(worst, std::abs(q[i] - s.initial.qd[j] / omega * std::sin(omega * t[i])));
    }
    // closure after 10 periods, relative to the amplitude
    const double amplitude = std::abs(s.initial.qd[j]) / omega;
    EXPECT_LT(std::abs(q[q.size() - 1]) / amplitude, 1e-6) << name;
    EXPECT_LT(std::abs(r.recording.Column("qd:" + name)[q.size() - 1] - s.initial.qd[j]) / std::abs(s.initial.qd[j]),
              1e-6)
        << name;
  }
  EXPECT_LT(worst, 1e-7);  // RK4 at ωh ≈ 0.007: global error ~1e-10, far inside
}

// Uncoupled, small amplitude: a start along mode i oscillates at ω_i of Eq. (3).
TEST(Simulation, UncoupledModeFrequenciesMatchModalAnalysis) {
  Scenario s = PendulumScenario("diagonal", 50);
  s.duration = 10;
  ModelPtr m = LoadModel(s.model);
  const BuiltStiffness built = BuildStiffness(m.get(), s.stiffness, {0, 0});
  const Modes modes = SolveModes(built.K_ref, built.M_ref);
  EXPECT_GT(modes.omega[1] / modes.omega[0], 5);  // diag(50): ≈ 5.63 and 36.1 rad/s
  for (int i = 0; i < 2; ++i) {
    const double epsilon = 1e-3;  // rad/s: small-amplitude limit, Coriolis terms ~ε²
    s.initial.qd = {epsilon * modes.zeta(0, i), epsilon * modes.zeta(1, i)};
    const RunResult r = RunScenario(s);
    ASSERT_FALSE(r.diverged());
    const double dt = s.timestep;
    for (const char* joint : {"qd:joint1", "qd:joint2"}) {
      const Eigen::VectorXd v = r.recording.Column(joint);
      if (v.cwiseAbs().maxCoeff() < 1e-9) continue;  // a node of this mode
      const SinusoidFit fit = FitSingleSinusoid(v, dt);
      EXPECT_NEAR(fit.omega / modes.omega[i], 1.0, 0.01) << "mode " << i << " " << joint;
    }
  }
}

// With a constant K (a true potential) and no damping, RK4 at 1 ms conserves total energy.
TEST(Simulation, ConstantStiffnessConservesEnergyWithGravityAndCoriolis) {
  Scenario s = PendulumScenario("scaled_inertia", 50);
  s.gravity = true;
  const RunResult r = RunScenario(s);
  ASSERT_FALSE(r.diverged());
  const Eigen::VectorXd E = r.recording.Column("E:total");
  const Eigen::VectorXd Ek = r.recording.Column("E:kin");
  ModelPtr m = LoadModel(s.model);
  DataPtr d = MakeData(m.get());
  const Eigen::Vector2d qd0(3, -2);
  EXPECT_NEAR(Ek[0], 0.5 * qd0.dot(MassMatrix(m.get(), d.get(), Eigen::Vector2d::Zero()) * qd0), 1e-12);
  const double drift = (E.array() - E[0]).abs().maxCoeff() / std::abs(E[0]);
  EXPECT_LT(drift, 1e-6);
}

// Different models and laws stepping at once in two threads give bit-identical recordings to
// running them one after the other: the plugin dispatch is per thread and per (model, data).
TEST(Simulation, TwoModelsInTwoThreadsMatchSequentialRunsBitForBit) {
  Scenario a = PendulumScenario("scaled_inertia", 50);
  a.stiffness.params.As<ScaledInertiaParams>()->mode = StiffnessMode::kConfiguration;
  a.cancel_bias = true;
  Scenario b;
  b.name = "arm";
  b.model = test::SourcePath("models/seven_dof_arm.xml");
  b.duration = 3;
  b.initial.q.assign(7, 0.1);
  b.initial.qd.assign(7, 0.5);
  b.stiffness.law = "diagonal";
  b.stiffness.params = DiagonalParams{{80}};
  const RunResult seq_a = RunScenario(a), seq_b = RunScenario(b);
  RunResult par_a, par_b;
  std::thread ta([&] { par_a = RunScenario(a); });
  std::thread tb([&] { par_b = RunScenario(b); });
  ta.join();
  tb.join();
  for (auto [seq, par] : {std::pair{&seq_a, &par_a}, std::pair{&seq_b, &par_b}}) {
    ASSERT_EQ(seq->recording.rows(), par->recording.rows());
    const size_t cols = seq->recording.columns().size();
    for (size_t r = 0; r < seq->recording.rows(); ++r) {
      for (size_t c = 0; c < cols; ++c) ASSERT_EQ(seq->recording.at(r, c), par->recording.at(r, c)) << r << "," << c;
    }
  }
  // and the arm really did feel its spring (the dispatch did not drop it)
  Scenario free_arm = b;
  free_arm.stiffness = StiffnessSpec{};  // law none
  const RunResult none = RunScenario(free_arm);
  EXPECT_NE(none.recording.at(none.recording.rows() - 1, 1), seq_b.recording.at(seq_b.recording.rows() - 1, 1));
}

TEST(Simulation, DivergenceIsReported) {
  Scenario s = PendulumScenario("diagonal", 1e12);  // ωh ≈ 1000: explicit Euler blows up
  s.integrator = Integrator::kEuler;
  s.duration = 1;
  const RunResult r = RunScenario(s);
  EXPECT_TRUE(r.diverged());
  EXPECT_FALSE(r.reason.empty());
  EXPECT_LT(r.stop_time, s.duration);
}

// MuJoCo's own checks reset the state to qpos0 at rest when a value is bad, and only count a
// warning: each kind of reset is a divergence, even though the state is finite afterwards.
TEST(Simulation, AnyStateResetByMujocoIsADivergence) {
  const ModelPtr m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
  for (const int warning : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL}) {
    DataPtr d = MakeData(m.get());
    mj_forward(m.get(), d.get());
    EXPECT_EQ(DivergenceReason(m.get(), d.get()), "");
    d->warning[warning].number = 1;
    EXPECT_NE(DivergenceReason(m.get(), d.get()).find("state was reset"), std::string::npos) << warning;
  }
  // as MuJoCo meets it: a velocity above mjMAXVAL is reset at the first step
  DataPtr d = MakeData(m.get());
  d->qvel[0] = 1e11;
  {
    const test::ExpectMujocoWarning reset("Nan, Inf or huge value in QVEL");  // the reset this test is about
    mj_step(m.get(), d.get());
  }
  EXPECT_EQ(d->qvel[0], 0);
  EXPECT_NE(DivergenceReason(m.get(), d.get()).find("qvel"), std::string::npos);
}

// RK4 at ωh ≈ 3.6 (k = 5000, h = 10 ms; RK4 is stable up to 2.83): the fast mode's energy grows
// ~20× per step. The energy check stops the run while every recorded value is still finite;
// with the check off the same run goes on until the state is no longer finite.
TEST(Simulation, EnergyBlowUpIsCaughtBeforeTheStateTurnsNonFinite) {
  Scenario s = PendulumScenario("diagonal", 5000);
  s.gravity = true;
  s.timestep = 0.01;
  s.record.rate = 100;
  s.initial.qd = {1, -1};
  const RunResult r = RunScenario(s);
  ASSERT_TRUE(r.diverged());
  EXPECT_EQ(r.reason.rfind("energy blow-up: E_total rose ", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find("divergence.energy_growth = 10 x the energy scale"), std::string::npos) << r.reason;
  ASSERT_GT(r.recording.rows(), 1u);
  for (size_t i = 0; i < r.recording.rows(); ++i) {
    for (size_t c = 0; c < r.recording.columns().size(); ++c) ASSERT_TRUE(std::isfinite(r.recording.at(i, c)));
  }
  EXPECT_NEAR(r.recording.at(r.recording.rows() - 1, 0), r.stop_time, 1e-9);  // the blow-up sample is kept

  s.divergence.energy_growth = 0;  // off
  const RunResult unchecked = [&] {
    // MuJoCo meets the non-finite acceleration, warns and resets the state: what ends this run
    const test::ExpectMujocoWarning reset("Nan, Inf or huge value in QACC");
    return RunScenario(s);
  }();
  ASSERT_TRUE(unchecked.diverged());
  EXPECT_EQ(unchecked.reason.find("energy"), std::string::npos) << unchecked.reason;
  EXPECT_GT(unchecked.stop_time, r.stop_time);
  std::cerr << "[measured] energy check stops at t = " << r.stop_time << " s (" << r.reason << "); without it: t = "
            << unchecked.stop_time << " s, " << unchecked.reason << "\n";
}

// The default energy_growth = 10 against the repository's free-simulation scenarios: the
// largest (E − E(0)) / S over every sample stays far below it (measured value printed).
TEST(Simulation, PaperScenariosStayFarBelowTheEnergyGrowthLimit) {
  double worst = -1e300;
  std::string worst_run;
  for (const char* file : {"scenarios/fig02_free_oscillation.yaml", "scenarios/fig02_gravity.yaml"}) {
    for (const Scenario& s : LoadScenarioFile(test::SourcePath(file)).variants) {
      const RunResult r = RunScenario(s);
      ASSERT_FALSE(r.diverged()) << s.name << "/" << s.variant << ": " << r.reason;
      ModelPtr m = PrepareModel(s);
      const Eigen::VectorXd E = r.recording.Column("E:total");
      Simulation::Energies e0{r.recording.Column("E:kin")[0], r.recording.Column("E:spring")[0],
                              r.recording.Column("E:gravity")[0]};
      const double growth = (E.array() - E[0]).maxCoeff() / EnergyScale(m.get(), e0);
      if (growth > worst) {
        worst = growth;
        worst_run = s.name + "/" + s.variant;
      }
    }
  }
  std::cerr << "[measured] largest energy growth / scale: " << worst << " (" << worst_run << ")\n";
  EXPECT_LT(worst, 0.1 * DivergenceSpec().energy_growth);
}

}  // namespace
}  // namespace xstiff
