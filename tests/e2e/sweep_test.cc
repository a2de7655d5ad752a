// `sweep:` grids: expansion into named runs, values at key paths (never leaking between runs),
// claims checked at every grid point, errors that name the value, and the sweep tables and
// plots a batch writes (each scenario written to a file first; the table alone:
// tests/unit/output/sweep_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "common/errors.h"
#include "figures/sweep_table.h"
#include "scenario/scenario.h"
#include "scenario_fixture.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/law_registry.h"
#include "stiffness/scaled_inertia_law.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult Matches(const std::string& text, const std::string& pattern) {
  if (std::regex_search(text, std::regex(pattern))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not match /" << pattern << "/";
}

class Sweep : public test::DoublePendulumScenario {
 protected:
  Sweep() : DoublePendulumScenario("sweep") {}
};

constexpr const char* kCoupledUncoupled = R"(
duration: 1
gravity: false
variants:
  c:
    stiffness: {law: scaled_inertia, lambda: 1, mode: fixed}
  u:
    stiffness: {law: diagonal, k: 1}
)";

TEST_F(Sweep, ExpandsEveryVariantAtEveryGridPointFirstAxisSlowest) {
  const ScenarioFile f = Load(std::string(kCoupledUncoupled) + R"(
sweep:
  lambda:
    values: [10, 50]
    set: {c: stiffness.lambda, u: stiffness.k}
  duration: [0.5, 2]
)");
  std::vector<std::string> names;
  for (const Scenario& s : f.variants) names.push_back(s.variant);
  EXPECT_EQ(names, (std::vector<std::string>{"c_lambda=10_duration=0.5", "c_lambda=10_duration=2",
                                             "c_lambda=50_duration=0.5", "c_lambda=50_duration=2",
                                             "u_lambda=10_duration=0.5", "u_lambda=10_duration=2",
                                             "u_lambda=50_duration=0.5", "u_lambda=50_duration=2"}));
  EXPECT_EQ(f.base_variants, (std::vector<std::string>{"c", "u"}));
  ASSERT_EQ(f.sweep.size(), 2u);
  EXPECT_EQ(f.sweep[0].name, "lambda");
  EXPECT_EQ(f.sweep[1].labels, (std::vector<std::string>{"0.5", "2"}));
  // each run got its own values: nodes shared with the base were copied, not changed
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(f.variants[0].stiffness).lambda, 10);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(f.variants[2].stiffness).lambda, 50);
  EXPECT_EQ(f.variants[0].duration, 0.5);
  EXPECT_EQ(f.variants[1].duration, 2);
  EXPECT_EQ(f.variants[4].stiffness.law, "diagonal");
  EXPECT_EQ(ParamsOf<DiagonalParams>(f.variants[4].stiffness).k, (std::vector<double>{10}));
  EXPECT_EQ(ParamsOf<DiagonalParams>(f.variants[7].stiffness).k, (std::vector<double>{50}));
  EXPECT_EQ(f.variants[5].base_variant, "u");
  ASSERT_EQ(f.variants[5].sweep.size(), 2u);
  EXPECT_EQ(f.variants[5].sweep[0].value, 10);
  EXPECT_EQ(f.variants[5].sweep[1].label, "2");
}

TEST_F(Sweep, ShortFormOnAFileWithoutVariantsNamesRunsByThePointAlone) {
  const ScenarioFile f = Load(R"(
duration: 1
stiffness: {law: scaled_inertia, lambda: 1, mode: fixed}
sweep:
  stiffness.lambda: [4, 9]
)");
  ASSERT_EQ(f.variants.size(), 2u);
  EXPECT_EQ(f.variants[0].variant, "lambda=4");
  EXPECT_EQ(f.variants[1].variant, "lambda=9");
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(f.variants[1].stiffness).lambda, 9);
  // ω = √λ for the orbit-closure metric follows the swept value
  EXPECT_NEAR(f.variants[1].metrics.omega_nominal, 3, 1e-12);
}

TEST_F(Sweep, ListEntriesAndNonScalarValuesWithLabels) {
  const ScenarioFile f = Load(R"(
duration: 1
initial: {q: [0.1, 0.2]}
stiffness: {law: scaled_inertia, lambda: 1, mode: fixed}
sweep:
  initial.q[1]: [0.3, -0.4]
  start:
    values: [[0.5, 0.6], [0.7, 0.8]]
    labels: [low, high]
    set: stiffness.q_ref
)");
  ASSERT_EQ(f.variants.size(), 4u);
  EXPECT_EQ(f.variants[0].variant, "q=0.3_start=low");
  EXPECT_EQ(f.variants[2].initial.q, (std::vector<double>{0.1, -0.4}));
  EXPECT_EQ(f.variants[1].stiffness.q_ref, (std::vector<double>{0.7, 0.8}));
  EXPECT_TRUE(std::isnan(f.variants[1].sweep[1].value));
}

TEST_F(Sweep, AClaimOnVariantsAsWrittenIsCheckedAtEveryGridPoint) {
  const ScenarioFile f = Load(std::string(kCoupledUncoupled) + R"(
sweep:
  lambda: {values: [10, 50], set: {c: stiffness.lambda, u: stiffness.k}}
report:
  variants: [c]
  claims:
    - text: c is smoother than u everywhere.
      checks: [{variant: c, metric: freq_spread, below: u}]
)");
  ASSERT_EQ(f.report.claims.size(), 1u);
  const auto& checks = f.report.claims[0].checks;
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0].variant, "c_lambda=10");
  EXPECT_EQ(checks[0].below, "u_lambda=10");
  EXPECT_EQ(checks[1].variant, "c_lambda=50");
  EXPECT_EQ(checks[1].below, "u_lambda=50");
  EXPECT_EQ(f.report.variants, (std::vector<std::string>{"c_lambda=10", "c_lambda=50"}));
}

TEST_F(Sweep, ErrorsNameTheSweepKeyOrTheValue) {
  const std::string base = kCoupledUncoupled;
  EXPECT_TRUE(Matches(Error(base + "sweep:\n  lambda: {values: [10], set: {c: stiffness.lambda}}\n"),
              R"(:11:\d+: sweep\.lambda\.set: no key path for variant 'u')"));
  EXPECT_TRUE(Matches(Error(base + "sweep:\n  lambda: {values: [10], set: {c: stiffness.lambda, w: stiffness.k}}\n"),
              R"(sweep\.lambda\.set\.w: unknown key; expected one of: c, u)"));
  EXPECT_TRUE(Matches(Error(base + "sweep:\n  wobble.x: [1, 2]\n"),
              R"(:11:3: sweep: key path 'wobble\.x' does not start with a scenario key)"));
  EXPECT_TRUE(Matches(Error(base + "sweep:\n  initial.q: [[1, 2], [3, 4]]\n"),
              R"(:11:15: sweep\.initial\.q\.values: this value cannot name an output folder; give the axis labels)"));
  EXPECT_TRUE(Matches(Error(base + "initial: {q: [0, 0]}\nsweep:\n  initial.q[2]: [1]\n"),
              R"(sweep: 'initial\.q\[2\]': index 2 is out of range; the list has 2 entries)"));
  EXPECT_TRUE(Matches(Error(base + "sweep:\n  duration: [1, 1]\n"),
              R"(sweep\.duration: label '1' appears twice)"));
  EXPECT_TRUE(Matches(Error(base + "sweep:\n  duration: []\n"),
              R"(sweep\.duration\.values: expected a non-empty list of values)"));
  // a bad value fails where the value is written, with the run it was for
  EXPECT_TRUE(Matches(Error(base + "sweep:\n  lambda: {values: [10, -5], set: {c: stiffness.lambda, u: stiffness.k}}\n"),
              R"(:11:\d+: stiffness\.lambda \(variant c_lambda=-5\): expected a positive number, got -5)"));
  // 2 variants × 101 × 100 values
  std::string big = base + "sweep:\n  duration: [";
  for (int i = 1; i <= 101; ++i) big += (i > 1 ? ", " : "") + std::to_string(i);
  big += "]\n  timestep: [";
  for (int i = 1; i <= 100; ++i) big += (i > 1 ? ", " : "") + std::string("0.00") + std::to_string(i % 9 + 1) + std::to_string(i);
  big += "]\n";
  EXPECT_TRUE(Matches(Error(big), R"(sweep: the grid expands to more than 10000 runs)"));
}

// The batch path end to end: a λ sweep of the free oscillation writes the sweep table into
// comparison.md/json and one plot per metric. Under Eq. (1) from Fig. 2's start, K = λ·M(q)
// keeps one frequency at every λ while diag(λ) keeps two modes whose ratio does not depend on
// λ (both scale as √λ; spread ≈ 1.46, docs/reproduction.md) — a physics check that could fail,
// not only a file check.
TEST_F(Sweep, BatchWritesSweepTablesAndPlots) {
  test::WriteText(dir / "osc.yaml", "model: " + test::SourcePath("models/double_pendulum.xml") + R"(
duration: 4
gravity: false
cancel_bias: true
initial: {q: [0, 0], qd: [3, -2]}
expect:
  freq_spread: {min: 0}
variants:
  c:
    stiffness: {law: scaled_inertia, lambda: 1, mode: configuration}
  u:
    stiffness: {law: diagonal, k: 1}
sweep:
  lambda: {values: [20, 80], set: {c: stiffness.lambda, u: stiffness.k}}
)");
  const fs::path out = dir / "out";
  const test::CliResult r = test::RunCli("batch " + (dir / "osc.yaml").string() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = test::ReadText(out / "osc" / "comparison.md");
  EXPECT_NE(md.find("**freq_spread** over the sweep\n\n| lambda | c | u |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "osc" / "sweep_freq_spread.png"));
  EXPECT_FALSE(fs::exists(out / "osc" / "phase_compare.png"));
  EXPECT_TRUE(fs::exists(out / "osc" / "u_lambda=80" / "timeseries.csv"));
  const std::string json = test::ReadText(out / "osc" / "comparison.json");
  const std::regex row(R"re("at": \{\s*"lambda": "80"\s*\},\s*"c": ([0-9.e-]+),\s*"u": ([0-9.e-]+))re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(json, m, row)) << json;
  EXPECT_LT(std::stod(m[1].str()), 1e-6);  // Eq. (1) with K = λM(q): q̈ = −λ(q − q0), one frequency
  EXPECT_NEAR(std::stod(m[2].str()), 1.46, 0.05);  // diag(80): the 5.6 and 36 rad/s of λ = 50, × √1.6
}

}  // namespace
}  // namespace xstiff
