// A throw with a variable stiffness (`optimal_control.vsa`, issue 30) as a scenario run: the keys
// read, written and loaded again, their errors located, the solve and its MuJoCo replay with
// K(s(t)) at every RK4 stage (ocp/vsa_spring.h), the replay's agreement with the optimiser and
// its energy balance with the stiffness mechanism's work.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "metrics/metric_names.h"
#include "ocp_support.h"
#include "run/run_kinds.h"
#include "scenario/scenario.h"

namespace xstiff::test {
namespace {

// Fig. 10's coupled double pendulum (K = 50·M(q0), hanging, T = 1 s, θ̇_max = 2 rad/s)
std::string Yaml(const std::string& vsa = "{kind: coupled, min: 25, max: 100, w_max: 200}",
                 const std::string& stiffness = "{law: scaled_inertia, lambda: 50, mode: fixed}") {
  return "model: " + DoublePendulumPath() + "\n"
         "timestep: 0.001\n"
         "integrator: RK4\n"
         "initial: {q: [0, 0]}\n"
         "stiffness: " + stiffness + "\n"
         "record: {rate: 1000}\n"
         "optimal_control: {T: 1.0, N: 30, theta_dot_max: 2.0, seed: 1, multistart: 1, vsa: " + vsa + "}\n";
}

ScenarioFile Load(const std::string& name, const std::string& yaml) {
  const auto dir = TempDir(name);
  WriteText(dir / "s.yaml", yaml);
  return LoadScenarioFile((dir / "s.yaml").string());
}

std::string LoadError(const std::string& name, const std::string& yaml) {
  try {
    Load(name, yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(VsaScenario, KeysAreReadWrittenAndLoadAgain) {
  const Scenario s = Load("vsa_keys", Yaml("{kind: uncoupled_each, min: 10, max: 90, w_max: 40}",
                                           "{law: diagonal, k: [50, 20]}")).variants.at(0);
  ASSERT_TRUE(s.optimal_control()->vsa.has_value());
  const OcpVsaSpec& v = *s.optimal_control()->vsa;
  EXPECT_EQ(v.kind, VsaKind::kUncoupledEach);
  EXPECT_EQ(v.min, 10);
  EXPECT_EQ(v.max, 90);
  EXPECT_EQ(v.w_max, 40);
  const std::string resolved = ResolvedScenarioYaml(s);
  EXPECT_NE(resolved.find("kind: uncoupled_each"), std::string::npos) << resolved;
  const auto dir = TempDir("vsa_keys_again");
  WriteText(dir / "s.yaml", resolved);
  const Scenario again = LoadScenarioFile((dir / "s.yaml").string()).variants.at(0);
  ASSERT_TRUE(again.optimal_control()->vsa.has_value());
  EXPECT_EQ(again.optimal_control()->vsa->w_max, 40);
  EXPECT_EQ(ResolvedScenarioYaml(again), resolved);
  // without vsa: nothing written, nothing read
  const Scenario fixed = Load("vsa_none", "model: " + DoublePendulumPath() +
                                             "\nstiffness: {law: diagonal, k: 50}\noptimal_control: {T: 0.5}\n").variants.at(0);
  EXPECT_FALSE(fixed.optimal_control()->vsa.has_value());
  EXPECT_EQ(ResolvedScenarioYaml(fixed).find("vsa:"), std::string::npos);
}

TEST(VsaScenario, BadKeysFailLocated) {
  auto expect = [](const std::string& name, const std::string& yaml, const std::string& pattern) {
    const std::string e = LoadError(name, yaml);
    EXPECT_TRUE(std::regex_search(e, std::regex(pattern))) << name << ": " << e;
  };
  expect("min0", Yaml("{min: 0, max: 100, w_max: 1}"), R"(:7:\d+: optimal_control\.vsa\.min: must be positive)");
  expect("minmax", Yaml("{min: 60, max: 40, w_max: 1}"), R"(optimal_control\.vsa\.max: must be at least vsa\.min)");
  expect("wneg", Yaml("{min: 25, max: 100, w_max: -1}"), R"(optimal_control\.vsa\.w_max: must be zero or positive)");
  expect("missing", Yaml("{min: 25, max: 100}"), R"(optimal_control\.vsa: missing w_max)");
  expect("unknown", Yaml("{min: 25, max: 100, w_max: 1, rate: 2}"), R"(optimal_control\.vsa\.rate: unknown key)");
  expect("kind", Yaml("{kind: uncoupled_common, min: 10, max: 100, w_max: 1}", "{law: diagonal, k: [50, 20]}"),
         R"(optimal_control\.vsa\.kind: the scenario's K is not of the uncoupled_common form)");
  expect("range", Yaml("{min: 60, max: 100, w_max: 1}"), R"(optimal_control\.vsa: the scenario's stiffness \(50\) lies outside)");
}

class VsaThrowRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(Load("vsa_run", Yaml()).variants.at(0));
    run_ = new RunResult(RunScenario(*scenario_));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static RunResult* run_;
};
Scenario* VsaThrowRun::scenario_ = nullptr;
RunResult* VsaThrowRun::run_ = nullptr;

TEST_F(VsaThrowRun, SolvesAndRecordsTheStiffness) {
  const RunResult& r = *run_;
  ASSERT_FALSE(r.diverged()) << r.reason;
  EXPECT_LE(r.extra_metrics.at("ipopt_status"), 1);
  for (const std::string& name : VsaThrowMetricNames()) EXPECT_EQ(r.extra_metrics.count(name), 1u) << name;
  for (const char* c : {"vsa:s0", "P:stiffness", "theta:joint1"}) EXPECT_GE(r.recording.Find(c), 0) << c;
  // λ(t) moves, within [25, 100] at every sample of the replay (the schedule between the points)
  const Eigen::VectorXd lambda = r.recording.Column("vsa:s0");
  EXPECT_GT(lambda.maxCoeff() - lambda.minCoeff(), 1.0);
  EXPECT_GE(lambda.minCoeff(), 25 * (1 - 1e-7));  // Ipopt's relaxed bounds
  EXPECT_LE(lambda.maxCoeff(), 100 * (1 + 1e-7));
}

TEST_F(VsaThrowRun, ReplayReachesTheOptimisersSpeed) {
  // the fixed-stiffness throws' replays reach 5e-6 to 3.6e-4 of the collocation's speed at N = 100
  // (docs/optimal_control.md), the coupled VSAs 4.2e-6 (slow) and 9.6e-6 (fast) there. N = 30
  // here, a coarser transcription: speed 2e-3 bounds it; q along the throw measured 1.06e-2 rad
  // (4.2e-5 at N = 100, the slow coupled VSA of scenarios/vsa_fig10_four_way.yaml), 2e-2 twice that
  EXPECT_LT(run_->extra_metrics.at("replay_speed_error"), 2e-3) << run_->extra_metrics.at("replay_speed_error");
  EXPECT_LT(run_->extra_metrics.at("replay_q_error_max"), 2e-2);
}

TEST_F(VsaThrowRun, ReplayedStiffnessWorkIsTheOptimisersWork) {
  // ∫ p_stiffness dt of the replay (trapezoid rule over the 1 ms samples) against the
  // collocation's Simpson sum (vsa_stiffness_work); the energy balance itself is closed on the
  // collocated trajectory (tests/unit/ocp/vsa_throw_test.cc)
  const Recording& rec = run_->recording;
  const Eigen::VectorXd t = rec.Column("time"), E = rec.Column("E:total"), p = rec.Column("P:stiffness");
  double W_stiffness = 0;
  for (Eigen::Index k = 1; k < t.size(); ++k) W_stiffness += 0.5 * (t[k] - t[k - 1]) * (p[k] + p[k - 1]);
  // the collocation's own integral (metrics) and the replay's agree to the transcription
  const double W_ocp = run_->extra_metrics.at("vsa_stiffness_work");
  EXPECT_NEAR(W_stiffness, W_ocp, 2e-2 * std::abs(E[E.size() - 1] - E[0])) << W_stiffness << " vs " << W_ocp;
}

// Issue 30 with issue 29's motors: the VSA optimum (ideal motors) replayed through a motor
// velocity loop, K(s(t)) on links and motors alike. As ε = 1/K_P → 0 the throw tends to its
// ideal replay at first order (Tikhonov): a tenfold K_P cuts the speed error about tenfold
// (measured 0.99-1.05 in the exponent on scenarios/vsa_fig10_velocity_loop.yaml at N = 100).
TEST(VsaThroughVelocityLoop, ConvergesToTheIdealReplayAtFirstOrder) {
  const Scenario s = Load("vsa_loop", Yaml() + "motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [100, 1000]}\n")
                         .variants.at(0);
  const RunResult r = RunScenario(s);
  ASSERT_FALSE(r.diverged()) << r.reason;
  for (const char* c : {"vsa:s0", "P:stiffness", "thetad:joint1", "tau:joint1"}) EXPECT_GE(r.recording.Find(c), 0) << c;
  // λ(t) in the loop replay is the optimum's schedule, as in the ideal replay
  const Eigen::VectorXd lambda = r.recording.Column("vsa:s0");
  EXPECT_GT(lambda.maxCoeff() - lambda.minCoeff(), 1.0);
  // the loop lags: a finite K_P loses speed, and loses it at first order in ε
  const double error = r.extra_metrics.at("motor_speed_error");
  EXPECT_GT(error, 1e-3);
  const double rate = r.extra_metrics.at("loop_convergence_rate");
  EXPECT_GT(rate, 0.8) << rate;
  EXPECT_LT(rate, 1.2) << rate;
}

TEST(VsaThroughVelocityLoop, TorqueControlIsRefusedLocated) {
  const std::string e = LoadError("vsa_torque", Yaml() + "motors: {control: torque, inertia: 0.1, torque_limit: 10}\n");
  EXPECT_TRUE(std::regex_search(e, std::regex(R"(:8:\d+: motors\.control: optimal_control\.vsa is optimised with ideal motors)"))) << e;
}

}  // namespace
}  // namespace xstiff::test
