// The freq_spread bounds of scenarios/byo/*.yaml are derived from `xstiff modes`, not copied:
// each bounded variant carries the command that gave its prediction and the margin it takes,
//   # derived: `xstiff modes ARGS` predicts freq_spread P; bound = P × F (min) | P + F (max)
// and this test re-runs the command, recomputes P from the scenario itself with the modes code
// (K at the scenario's q0, its joints; the rest free, as a free run leaves them), and checks that
// the printed P is that number and the bound sits where the margin puts it.
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dynamics/modes.h"
#include "dynamics/rigid_body.h"
#include "scenario/scenario.h"
#include "scenario/scenario_model.h"
#include "stiffness/stiffness_builder.h"
#include "test_support.h"

namespace xstiff {
namespace {

// freq_spread of the scenario's K at its q0, by the modes code (the rest free, as in a free run)
double PredictedSpread(const Scenario& s) {
  const mjModel* m = PreparedModelOf(s)->get();
  const BuiltStiffness built = BuildStiffness(m, s.stiffness, s.initial.q, s.initial.qd);
  if (static_cast<int>(built.joints.size()) == m->nv) return FrequencySpread(SolveModes(built.K_ref, built.M_ref));
  DataPtr d = MakeData(m);
  const Eigen::MatrixXd M = MassMatrix(m, d.get(), Eigen::Map<const Eigen::VectorXd>(s.initial.q.data(), m->nq));
  std::vector<int> a;
  for (const ScalarJoint& j : built.joints) a.push_back(j.dof_adr);
  return FrequencySpread(SolveSubsetModes(built.K_ref, M, a).free);
}

TEST(ByoBounds, EveryFreqSpreadBoundIsDerivedFromModes) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("scenarios/byo"))) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = test::ReadText(entry.path());
    for (const Scenario& s : LoadScenarioFile(entry.path().string()).variants) {
      for (const Expectation& e : s.expect) {
        if (e.metric != "freq_spread") continue;
        SCOPED_TRACE(entry.path().filename().string() + " " + s.variant);
        // the variant's block up to its expectations: the comment stands above them
        const size_t start = text.find("\n  " + s.variant + ":\n");
        ASSERT_NE(start, std::string::npos);
        const std::string block = text.substr(start, text.find("expect:", start) - start);
        std::smatch d;
        const std::regex derived(R"(# derived: `xstiff modes ([^`]+)` predicts freq_spread ([0-9.e+-]+); bound = P (×|\+) ([0-9.e+-]+))");
        ASSERT_TRUE(std::regex_search(block, d, derived)) << block;
        const double printed = std::stod(d[2]), factor = std::stod(d[4]);

        // the command as written, from the repository root
        const test::CliResult r = test::RunShell("cd " + test::SourcePath("") + " && " + XSTIFF_CLI + " modes " +
                                                 d[1].str() + " --json 2>&1");
        ASSERT_EQ(r.exit_code, 0) << d[1] << "\n" << r.output;
        const double from_cli = nlohmann::json::parse(r.output.substr(r.output.find('{')))["freq_spread"].get<double>();
        const double from_scenario = PredictedSpread(s);
        // the command is the scenario's (same K, same q0), and P is what it prints (3 digits)
        EXPECT_NEAR(from_cli, from_scenario, 1e-9 + 1e-9 * from_scenario);
        EXPECT_NEAR(printed, from_cli, 5e-3 * from_cli + 5e-4);
        if (d[3] == "×") {
          ASSERT_TRUE(e.min.has_value());
          EXPECT_LE(*e.min, factor * from_cli) << "the min bound must sit below the prediction by its margin";
          EXPECT_GE(*e.min, 0.9 * factor * from_cli) << "the min bound is the prediction × F, rounded down";
        } else {
          ASSERT_TRUE(e.max.has_value());
          EXPECT_GE(*e.max, from_cli + factor * (1 - 1e-9)) << "the max bound must sit above the prediction by its margin";
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 8);  // four arms, coupled and uncoupled
}

}  // namespace
}  // namespace xstiff
