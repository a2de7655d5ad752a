// A throw with torque-controlled motors (`motors: {control: torque}`, the Eq. 13-14 problem on the
// full Eq. 8-9 dynamics) as a scenario run: the keys, the solve, the MuJoCo replay of
// lib/ocp/motor_replay.h on the motor-side model (its bounds, its agreement with the optimiser,
// its energy balance), the resolved scenario loading again, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "metrics/metric_names.h"
#include "ocp_support.h"
#include "run/run_kinds.h"
#include "scenario/scenario.h"

namespace xstiff::test {
namespace {

constexpr double kTauMax = 10;        // N·m
constexpr double kThetaDotMax = 2;    // rad/s

// Fig. 10's coupled double pendulum (K = 50·M(q0), hanging, T = 1 s) with motors B = 0.1 kg·m²
std::string Yaml(const std::string& motors = "{control: torque, inertia: 0.1, torque_limit: 10}",
                 const std::string& extra = "") {
  return "model: " + DoublePendulumPath() + "\n"
         "timestep: 0.001\n"
         "integrator: RK4\n"
         "initial: {q: [0, 0]}\n"
         "stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\n"
         "record: {rate: 1000}\n"
         "motors: " + motors + "\n" + extra +
         "optimal_control: {T: 1.0, N: 50, theta_dot_max: 2.0, seed: 1, multistart: 1}\n";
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

TEST(MotorThrowScenario, TorqueLimitIsReadWrittenAndLoadsAgain) {
  const Scenario s = Load("keys", Yaml("{control: torque, inertia: [0.1, 0.05], torque_limit: [10, 4]}")).variants.at(0);
  ASSERT_TRUE(s.motors.has_value());
  EXPECT_EQ(s.motors->torque_limit, (std::vector<double>{10, 4}));
  const std::string resolved = ResolvedScenarioYaml(s);
  EXPECT_NE(resolved.find("torque_limit: [10, 4]"), std::string::npos) << resolved;
  // the resolved scenario is a scenario: it loads to the same motors
  const auto dir = TempDir("keys_again");
  WriteText(dir / "s.yaml", resolved);
  const Scenario again = LoadScenarioFile((dir / "s.yaml").string()).variants.at(0);
  EXPECT_EQ(again.motors->torque_limit, s.motors->torque_limit);
  EXPECT_EQ(again.motors->inertia, s.motors->inertia);
  EXPECT_EQ(ResolvedScenarioYaml(again), resolved);
}

TEST(MotorThrowScenario, BadTorqueKeysFailLocated) {
  EXPECT_TRUE(std::regex_search(LoadError("nolimit", Yaml("{control: torque, inertia: 0.1}")),
                                std::regex(R"(s\.yaml:7:\d+: motors\.control: .*set torque_limit)")))
      << LoadError("nolimit", Yaml("{control: torque, inertia: 0.1}"));
  EXPECT_TRUE(std::regex_search(LoadError("zero", Yaml("{control: torque, inertia: 0.1, torque_limit: 0}")),
                                std::regex(R"(s\.yaml:7:\d+: motors\.torque_limit: expected a torque limit > 0)")));
  EXPECT_TRUE(std::regex_search(LoadError("count", Yaml("{control: torque, inertia: 0.1, torque_limit: [1, 2, 3]}")),
                                std::regex(R"(motors\.torque_limit: expected one value or one per motor)")));
  EXPECT_TRUE(std::regex_search(
      LoadError("velocity", Yaml("{control: velocity_loop, inertia: 0.1, kp: 5, torque_limit: 5}")),
      std::regex(R"(motors\.torque_limit: .*not torque-controlled)")));
  EXPECT_TRUE(std::regex_search(LoadError("noinertia", Yaml("{control: torque, torque_limit: 5}")),
                                std::regex(R"(set inertia)")));
  // the motor metrics are expectations of a torque-controlled throw only
  EXPECT_EQ(LoadError("expect_ok", Yaml("{control: torque, inertia: 0.1, torque_limit: 10}",
                                        "expect: {motor_tau_peak: {max: 10}}\n")), "");
  EXPECT_NE(LoadError("expect_bad", Yaml("{control: ideal}", "expect: {motor_tau_peak: {max: 10}}\n")).find("unknown metric"),
            std::string::npos);
}

class MotorThrowRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(Load("run", Yaml()).variants.at(0));
    run_ = new RunResult(RunScenario(*scenario_));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static RunResult* run_;
};
Scenario* MotorThrowRun::scenario_ = nullptr;
RunResult* MotorThrowRun::run_ = nullptr;

TEST_F(MotorThrowRun, SolvesAndRecordsTheMotorColumns) {
  const RunResult& r = *run_;
  ASSERT_FALSE(r.diverged()) << r.reason;
  EXPECT_LE(r.extra_metrics.at("ipopt_status"), 1);
  EXPECT_LT(r.extra_metrics.at("constraint_violation"), 1e-6);
  // a throw: faster than a rigid arm at the motors' speed limit (2.04 m/s)
  EXPECT_GT(r.extra_metrics.at("ee_speed_ratio"), 1.0);
  for (const std::string& name : ThrowMetricNames({"joint1", "joint2"})) EXPECT_EQ(r.extra_metrics.count(name), 1u) << name;
  for (const std::string& name : MotorThrowMetricNames()) EXPECT_EQ(r.extra_metrics.count(name), 1u) << name;
  for (const char* c : {"theta:joint1", "u:joint2", "ocp:q:joint1", "thetad:joint1", "tau:joint2", "E:motor", "P:motor"}) {
    EXPECT_GE(r.recording.Find(c), 0) << c;
  }
  EXPECT_EQ(r.recording.rows(), 1001u);  // every step of 1 ms over T = 1 s, and t = 0
}

TEST_F(MotorThrowRun, ReplayKeepsTheTorqueAndMotorRateLimits) {
  const RunResult& r = *run_;
  // τ: each step holds the mean of the collocation's quadratic, whose Bernstein coefficients
  // are bounded (control_shape.h); Ipopt relaxes bounds by 1e-8 relative (bound_relax_factor)
  const double tau_peak = r.extra_metrics.at("motor_tau_peak");
  EXPECT_LE(tau_peak, kTauMax * (1 + 1e-7));
  const Eigen::VectorXd tau1 = r.recording.Column("tau:joint1"), tau2 = r.recording.Column("tau:joint2");
  EXPECT_LE(std::max(tau1.cwiseAbs().maxCoeff(), tau2.cwiseAbs().maxCoeff()), kTauMax * (1 + 1e-7));
  EXPECT_GT(tau_peak, 0.99 * kTauMax);  // the limit is what the throw presses against
  // θ̇ is a state: the collocation bounds its cubic everywhere (motor_rate_shape.h), and MuJoCo's
  // θ̇ differs from that cubic by the transcription's error (N = 50 here). Measured 2.0047 rad/s
  // (2.3e-3 over); 1e-2 is four times that. Without the shape rows it was 2.05-2.46 (N = 100).
  EXPECT_LE(r.extra_metrics.at("motor_rate_peak"), kThetaDotMax * (1 + 1e-2));
}

TEST_F(MotorThrowRun, ReplayReachesTheOptimisersSpeed) {
  // the ideal throws' replays reach 5e-6 (Fig. 10 coupled) to 3.6e-4 (uncoupled) of the
  // collocation's speed at N = 100 (docs/optimal_control.md); measured here (N = 50): 8.3e-5,
  // and 6.0e-5 rad for q along the whole throw. 5e-4: the ideal throws' level, rounded up.
  EXPECT_LT(run_->extra_metrics.at("replay_speed_error"), 5e-4);
  EXPECT_LT(run_->extra_metrics.at("replay_q_error_max"), 5e-4);
}

TEST_F(MotorThrowRun, TheMotorsWorkIsTheGainOfTotalEnergy) {
  // Eq. (8)-(9) without damping: d/dt (E_kin + E_spring + E_gravity + ½θ̇ᵀBθ̇) = θ̇ᵀτ (P:motor), so
  // E:total(T) − E:total(0) is the motors' work; τ is constant over each 1 ms step (every step
  // is a sample here), so that work is exactly Σ_k τ_k·(θ_k − θ_{k−1})
  const Recording& rec = run_->recording;
  const Eigen::VectorXd total = rec.Column("E:total");
  const Eigen::VectorXd sum = rec.Column("E:kin") + rec.Column("E:spring") + rec.Column("E:gravity") + rec.Column("E:motor");
  EXPECT_LT((total - sum).cwiseAbs().maxCoeff(), 1e-9 * (1 + total.cwiseAbs().maxCoeff()));
  EXPECT_GT(rec.Column("E:motor").maxCoeff(), 0.0);
  double work = 0;
  for (const char* j : {"joint1", "joint2"}) {
    const Eigen::VectorXd tau = rec.Column(std::string("tau:") + j), theta = rec.Column(std::string("theta:") + j);
    for (Eigen::Index k = 1; k < tau.size(); ++k) work += tau[k] * (theta[k] - theta[k - 1]);
  }
  const double gain = total[total.size() - 1] - total[0];
  EXPECT_GT(gain, 1.0);  // J: the throw puts energy in
  // exact for the continuous system; measured 6.8e-11 relative, RK4's energy error over 1000
  // steps; 1e-8 leaves two decades
  EXPECT_NEAR(work, gain, 1e-8 * gain);
}

TEST_F(MotorThrowRun, SameScenarioGivesBitIdenticalResults) {
  const RunResult again = RunScenario(*scenario_);
  ASSERT_EQ(again.recording.rows(), run_->recording.rows());
  for (size_t i = 0; i < again.recording.rows(); ++i) {
    for (size_t c = 0; c < again.recording.columns().size(); ++c) {
      ASSERT_EQ(again.recording.at(i, c), run_->recording.at(i, c));
    }
  }
  EXPECT_EQ(again.extra_metrics, run_->extra_metrics);
}

}  // namespace
}  // namespace xstiff::test
