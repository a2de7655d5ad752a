// Scenarios with `optimal_control:`: the strict section parser, the resolved writer, the
// RunScenario dispatch to RunOptimalControl, determinism, and a failed solve as a failed run.
#include <gtest/gtest.h>

#include <regex>

#include "metrics/metric_names.h"
#include "run/run_kinds.h"
#include "ocp/throw_metrics.h"
#include "ocp_support.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace xstiff::test {
namespace {

const std::string kBase =
    "initial: {q: [0, 0]}\n"
    "stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\n";

std::string Yaml(const std::string& section, const std::string& extra = "") {
  return "model: " + DoublePendulumPath() + "\n" + kBase + extra + "optimal_control:\n" + section;
}

ScenarioFile Load(const std::string& name, const std::string& yaml) {
  const auto dir = TempDir(name);
  WriteText(dir / "s.yaml", yaml);
  return LoadScenarioFile((dir / "s.yaml").string());
}

// the InputError message of loading yaml ("" if it loads)
std::string LoadError(const std::string& name, const std::string& yaml) {
  try {
    Load(name, yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OcpScenario, SectionParsesWithDefaultsAndSetsTheDuration) {
  const ScenarioFile f = Load("parse", Yaml("  T: 0.5\n  theta_dot_max: 3\n  hessian: lbfgs\n  multistart: 2\n"));
  const Scenario& s = f.variants.at(0);
  ASSERT_TRUE(s.optimal_control() != nullptr);
  EXPECT_EQ(s.optimal_control()->T, 0.5);
  EXPECT_EQ(s.optimal_control()->theta_dot_max, 3);
  EXPECT_EQ(s.optimal_control()->hessian, OcpHessian::kLbfgs);
  EXPECT_EQ(s.optimal_control()->multistart, 2);
  EXPECT_EQ(s.optimal_control()->N, 100);
  EXPECT_EQ(s.duration, 0.5);  // the replay over [0, T] is the run
  const std::string resolved = ResolvedScenarioYaml(s);
  EXPECT_NE(resolved.find("optimal_control:"), std::string::npos);
  EXPECT_NE(resolved.find("theta_dot_max: 3"), std::string::npos);
}

TEST(OcpScenario, VariantsMergeTheSectionKeyByKey) {
  const ScenarioFile f = Load("merge", Yaml("  T: 0.5\n  N: 40\n") +
                                           "variants:\n  a: {}\n  b: {optimal_control: {T: 0.75}}\n");
  EXPECT_EQ(f.variants.at(0).optimal_control()->T, 0.5);
  EXPECT_EQ(f.variants.at(1).optimal_control()->T, 0.75);
  EXPECT_EQ(f.variants.at(1).optimal_control()->N, 40);
}

TEST(OcpScenario, BadSectionsFailWithFileLineColumn) {
  EXPECT_TRUE(std::regex_search(LoadError("unknown", Yaml("  T: 0.5\n  bogus: 1\n")),
                                std::regex(R"(s\.yaml:6:3: optimal_control\.bogus: unknown key)")))
      << LoadError("unknown", Yaml("  T: 0.5\n  bogus: 1\n"));
  EXPECT_TRUE(std::regex_search(LoadError("N", Yaml("  N: 2.5\n")), std::regex(R"(optimal_control\.N: expected a whole)")));
  EXPECT_TRUE(std::regex_search(LoadError("hess", Yaml("  hessian: newton\n")), std::regex("exact \\| lbfgs")));
  EXPECT_TRUE(std::regex_search(LoadError("solver", Yaml("  linear_solver: ma57\n")), std::regex("ldlt \\| mumps")));
  EXPECT_TRUE(std::regex_search(LoadError("scaling", Yaml("  scaling: equilibration\n")), std::regex("none \\| bounds")));
  EXPECT_TRUE(std::regex_search(LoadError("steps", Yaml("  T: 0.0005\n")), std::regex("whole number of timesteps")));
  EXPECT_TRUE(std::regex_search(LoadError("dir", Yaml("  objective: direction\n  direction: [0, 0]\n")),
                                std::regex("three numbers")));
}

TEST(OcpScenario, RejectsWhatEquationTwelveCannotRepresent) {
  const std::string section = "  T: 0.5\n";
  auto with = [&](const std::string& stiffness, const std::string& extra) {
    // extra may set initial: itself (a key given twice is an error)
    const std::string initial = extra.rfind("initial:", 0) == 0 ? "" : "initial: {q: [0, 0]}\n";
    return "model: " + DoublePendulumPath() + "\n" + initial + "stiffness: " + stiffness + "\n" + extra +
           "optimal_control:\n" + section;
  };
  const std::string fixed = "{law: scaled_inertia, lambda: 50, mode: fixed}";
  EXPECT_NE(LoadError("cfg", with("{law: scaled_inertia, lambda: 50, mode: configuration}", "")).find("mode fixed"),
            std::string::npos);
  EXPECT_NE(LoadError("none", with("{law: none}", "")).find("needs a spring"), std::string::npos);
  EXPECT_NE(LoadError("damp", with(fixed, "damping: 0.1\n")).find("damping"), std::string::npos);
  EXPECT_NE(LoadError("qd", with(fixed, "initial: {q: [0, 0], qd: [1, 0]}\n")).find("starts at rest"),
            std::string::npos);
}

TEST(OcpScenario, ThrowMetricsAreValidExpectationsOnlyWithTheSection) {
  EXPECT_EQ(LoadError("expect_ok", Yaml("  T: 0.5\n", "expect: {ee_speed_final: {min: 1}}\n")), "");
  const std::string plain = "model: " + DoublePendulumPath() + "\n" + kBase + "expect: {ee_speed_final: {min: 1}}\n";
  EXPECT_NE(LoadError("expect_bad", plain).find("unknown metric"), std::string::npos);
}

class OcpRun : public ::testing::Test {
 protected:
  static Scenario Small(const std::string& extra = "") {
    return Load("run", Yaml("  T: 0.5\n  N: 30\n  seed: 3\n" + extra)).variants.at(0);
  }
};

TEST_F(OcpRun, RunScenarioSolvesAndReplays) {
  const RunResult r = RunScenario(Small());
  ASSERT_FALSE(r.diverged()) << r.reason;
  EXPECT_EQ(r.extra_metrics.at("ipopt_status"), 0);
  EXPECT_GT(r.extra_metrics.at("ipopt_iterations"), 0);
  EXPECT_LT(r.extra_metrics.at("constraint_violation"), 1e-6);
  EXPECT_GT(r.extra_metrics.at("ee_speed_final"), 0.5);
  EXPECT_LT(r.extra_metrics.at("replay_speed_error"), 0.02);  // the issue's 2 % agreement
  EXPECT_NEAR(r.stop_time, 0.5, 1e-12);
  EXPECT_EQ(r.recording.rows(), 501u);
  for (const char* c : {"theta:joint1", "u:joint2", "ee:speed", "ocp:qd:joint1", "E_cross:joint1", "E:kin:link2"}) {
    EXPECT_GE(r.recording.Find(c), 0) << c;
  }
  for (const std::string& name : ThrowMetricNames({"joint1", "joint2"})) {
    EXPECT_EQ(r.extra_metrics.count(name), 1u) << name;
  }
}

TEST_F(OcpRun, SameScenarioGivesBitIdenticalResults) {
  const RunResult a = RunScenario(Small()), b = RunScenario(Small());
  ASSERT_EQ(a.recording.rows(), b.recording.rows());
  for (size_t i = 0; i < a.recording.rows(); ++i) {
    for (size_t c = 0; c < a.recording.columns().size(); ++c) ASSERT_EQ(a.recording.at(i, c), b.recording.at(i, c));
  }
  EXPECT_EQ(a.extra_metrics, b.extra_metrics);
}

TEST_F(OcpRun, FailedSolveIsAFailedRun) {
  const RunResult r = RunScenario(Small("  max_iter: 2\n"));
  EXPECT_TRUE(r.diverged());
  EXPECT_EQ(r.ending, RunEnding::kSolverFailed);
  EXPECT_EQ(r.reason.rfind("Ipopt: Maximum_Iterations_Exceeded (best of 1 start(s): 2 iterations, objective ", 0), 0u)
      << r.reason;
  EXPECT_NE(r.reason.find("constraint violation "), std::string::npos) << r.reason;
  EXPECT_EQ(r.extra_metrics.at("ipopt_status"), -1);
  EXPECT_EQ(r.extra_metrics.at("ipopt_iterations"), 2);
  EXPECT_GT(r.recording.rows(), 0u);  // the returned point is still replayed and kept
}

}  // namespace
}  // namespace xstiff::test
