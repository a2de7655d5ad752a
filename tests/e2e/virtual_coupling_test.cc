// The virtual cross-coupling on the Panda (paper §3, Eq. 6-7): harmonic motion at √λ,
// limit reports, the scenario keys, hold triggers and torque noise, on scenarios written for the
// test. The shipped push and hold, and the ellipse fit: tests/unit/virtual/virtual_coupling_test.cc.
#include <gtest/gtest.h>

#include <regex>

#include "common/errors.h"
#include "metrics/ellipse_fit.h"
#include "metrics/single_frequency.h"
#include "output/variant_outputs.h"
#include "scenario/scenario.h"
#include "scenario_runs.h"
#include "test_support.h"

namespace xstiff {
namespace {

using test::Metric;
using test::RunOnly;

// A virtual-coupling scenario file on the Panda at q_ready; `extra` adds keys (YAML, top level).
std::string WriteScenario(const std::string& name, const std::string& extra) {
  const auto dir = test::TempDir(name);
  const std::string path = (dir / (name + ".yaml")).string();
  // a key of extra replaces the default line (a key given twice is an error)
  const auto unless_given = [&](const std::string& key, const std::string& line) {
    const bool given = extra.rfind(key + ":", 0) == 0 || extra.find("\n" + key + ":") != std::string::npos;
    return given ? std::string() : line;
  };
  test::WriteText(path, "model: " + test::SourcePath("models/panda.xml") + "\n" +
                            unless_given("integrator", "integrator: Euler\n") +
                            unless_given("initial", "initial: {q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n") +
                            extra);
  return path;
}

// Eq. (6) with K = λ·M(q), no interaction: q̂̈ = −λ(q̂ − q̂0) exactly, so every active joint
// of the robot, which tracks q̂̇, oscillates at √λ.

TEST(VirtualCoupling, OffEquilibriumWithoutInteractionIsHarmonicAtSqrtLambda) {
  const std::string path = WriteScenario("harmonic",
                                         "duration: 4.0\n"
                                         "virtual: {}\n"
                                         "stiffness: {law: scaled_inertia, lambda: 10, mode: configuration,\n"
                                         "            joints: [joint1, joint2, joint4], q_ref: [0.1, -0.685, -2.456]}\n");
  const VariantOutcome o = RunOnly(path, "default");
  ASSERT_FALSE(o.run.diverged()) << o.run.reason;
  ASSERT_EQ(o.run.reason, "");
  const double dt = 0.001, omega = std::sqrt(10.0);
  for (const char* j : {"joint1", "joint2", "joint4"}) {
    const SinusoidFit qd = FitSingleSinusoid(o.run.recording.Column(std::string("qd:") + j), dt);
    EXPECT_NEAR(qd.omega, omega, 2e-3 * omega) << j;
    EXPECT_GT(qd.fit, 0.999) << j;
    const SinusoidFit qhatd = FitSingleSinusoid(o.run.recording.Column(std::string("qhatd:") + j), dt);
    EXPECT_NEAR(qhatd.omega, omega, 1e-4 * omega) << j;
  }
  EXPECT_EQ(Metric(o, "limit_violations"), 0);
  EXPECT_LT(Metric(o, "track_err_rel"), 0.05);
  // the joints not in the virtual system are commanded to hold still: only the impedance's
  // compliance lets them yield to the others' reaction torques (≈ 0.4 N·m / 3000 N·m/rad)
  const Eigen::VectorXd q3 = o.run.recording.Column("q:joint3");
  EXPECT_LT((q3.array() - q3[0]).abs().maxCoeff(), 1e-3);
}

TEST(VirtualCoupling, AViolatedLimitAbortsTheMotionAndIsReported) {
  const std::string path = WriteScenario("limit",
                                         "duration: 2.0\n"
                                         "virtual: {}\n"
                                         "stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}\n"
                                         "interactions:\n"
                                         "  - push: {direction: [1, 0, 0], peak: 300, start: 0.1, duration: 0.3}\n");
  const VariantOutcome o = RunOnly(path, "default");
  EXPECT_EQ(Metric(o, "limit_violations"), 1);
  EXPECT_EQ(Metric(o, "aborted"), 1);
  EXPECT_NE(o.run.reason.find("motion aborted"), std::string::npos) << o.run.reason;
  EXPECT_LT(o.run.stop_time, 0.5);
}

TEST(VirtualCoupling, ScenarioKeysAreStrictAndLocated) {
  auto error_of = [](const std::string& extra) {
    try {
      LoadScenarioFile(WriteScenario("strict", "stiffness: {law: diagonal, k: 10}\n" + extra));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_TRUE(std::regex_search(error_of("virtual: {}\ninteractions:\n  - push: {peek: 3}\n"),
                                std::regex(R"(strict\.yaml:\d+:\d+: interactions\[0\]\.push.*peek)")));
  EXPECT_NE(error_of("virtual: {}\nintegrator: RK4\n").find("set integrator: Euler"), std::string::npos);
  EXPECT_NE(error_of("robot: {}\n").find("add a `virtual:` section"), std::string::npos);
  EXPECT_NE(error_of("virtual: {}\ninteractions:\n  - hold: {joint: joint3, trigger: {event: zero_crossing}}\n")
                .find("unknown active joint 'joint3'"),
            std::string::npos);
  // without stiffness.joints the paper's joints 1, 2, 4 are active
  const ScenarioFile ok = LoadScenarioFile(WriteScenario("defaults", "stiffness: {law: diagonal, k: 10}\nvirtual: {}\n"));
  EXPECT_EQ(ok.variants[0].stiffness.joints, (std::vector<std::string>{"joint1", "joint2", "joint4"}));
  EXPECT_NE(ResolvedScenarioYaml(ok.variants[0]).find("filter_cutoff: 100"), std::string::npos);
}

// The two event triggers agree where they should: for a harmonic q2 the speed peaks as the
// displacement crosses zero (t ≈ 1.491 s here), the peak detector firing a little later.
TEST(VirtualCoupling, HoldTriggersFireAtTheEquilibriumCrossingAndTheSpeedPeak) {
  auto grab_time = [](const std::string& event) {
    const std::string path = WriteScenario("trigger_" + event,
                                           "duration: 1.8\nvirtual: {}\n"
                                           "initial: {q: [0, -0.885, 0, -2.356, 0, 1.571, 0.785]}\n"
                                           "stiffness: {law: scaled_inertia, lambda: 10, mode: configuration,\n"
                                           "            joints: [joint2, joint4], q_ref: [-0.785, -2.356]}\n"
                                           "interactions:\n"
                                           "  - hold: {joint: joint2, trigger: {event: " + event +
                                               ", after: 1.0}, duration: 0.2, damping: 5, ramp: 0.05}\n");
    const VariantOutcome o = RunOnly(path, "default");
    for (const std::string& w : o.run.warnings) {
      std::smatch match;
      if (std::regex_search(w, match, std::regex(R"(event t = ([0-9.]+) s: hold joint2 grabs)"))) return std::stod(match[1]);
    }
    return -1.0;
  };
  const double quarter = 0.25 * 2 * M_PI / std::sqrt(10.0), crossing = 3 * quarter;  // q2 starts at an extreme
  EXPECT_NEAR(grab_time("zero_crossing"), crossing, 0.01);
  const double peak = grab_time("velocity_peak");
  EXPECT_GT(peak, crossing - 0.005);
  EXPECT_LT(peak, crossing + 0.03);
}

// τ_ext noise comes from a generator seeded by the scenario: same seed, same run.
TEST(VirtualCoupling, TorqueNoiseIsSeededAndFiltered) {
  auto final_q1 = [](const std::string& seed) {
    const std::string path = WriteScenario("noise_" + seed,
                                           "duration: 0.5\n"
                                           "virtual: {tau_ext_noise: 0.5, tau_ext_filter: 20, seed: " + seed + "}\n"
                                           "stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}\n");
    const VariantOutcome o = RunOnly(path, "default");
    return o.run.recording.Column("qhat:joint1").tail(1)[0];
  };
  EXPECT_EQ(final_q1("7"), final_q1("7"));
  EXPECT_NE(final_q1("7"), final_q1("8"));
  EXPECT_NE(final_q1("7"), 0.0);
}

}  // namespace
}  // namespace xstiff
