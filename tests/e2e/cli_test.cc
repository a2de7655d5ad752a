// The xstiff binary end to end: outputs, exit codes, and nothing written for bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <regex>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

TEST(Cli, RunWritesTimeseriesMetricsAndComparison) {
  const fs::path out = test::TempDir("cli_run");
  const test::CliResult r =
      test::RunCli("run " + test::SourcePath("scenarios/fig02_free_oscillation.yaml") + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path scenario = out / "fig02_free_oscillation";
  for (const char* variant : {"coupled", "uncoupled"}) {
    const std::string csv = test::ReadText(scenario / variant / "timeseries.csv");
    const std::string header = csv.substr(0, csv.find('\n'));
    EXPECT_EQ(header,
              "time,q:joint1,q:joint2,qd:joint1,qd:joint2,ee:x,ee:y,ee:z,E:kin,E:spring,E:gravity,E:total");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10002);  // header + 10 s at 1 kHz + t = 0
    const std::string metrics = test::ReadText(scenario / variant / "metrics.json");
    for (const char* key : {"\"mujoco_version\": \"2.2.2\"", "\"cpu_architecture\"", "\"scenario_hash\"",
                            "\"resolved_scenario\"", "\"freq_spread\""}) {
      EXPECT_NE(metrics.find(key), std::string::npos) << key;
    }
    EXPECT_TRUE(fs::exists(scenario / variant / "scenario.yaml"));
  }
  EXPECT_TRUE(fs::exists(scenario / "comparison.json"));
  EXPECT_NE(test::ReadText(scenario / "comparison.md").find("| freq_spread |"), std::string::npos);
  // the paper figure, with its caption beside it (not baked into the figure)
  for (const char* f : {"fig02.svg", "fig02.pdf", "fig02.png"}) EXPECT_TRUE(fs::exists(scenario / f)) << f;
  EXPECT_EQ(test::ReadText(scenario / "fig02.caption.txt").rfind("Fig. 2. Phase plots", 0), 0u);
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

TEST(Cli, SameScenarioGivesByteIdenticalOutputs) {
  const fs::path a = test::TempDir("cli_det_a"), b = test::TempDir("cli_det_b");
  const std::string file = test::SourcePath("scenarios/fig02_free_oscillation.yaml");
  ASSERT_EQ(test::RunCli("run " + file + " --variant uncoupled --out " + a.string()).exit_code, 0);
  ASSERT_EQ(test::RunCli("run " + file + " --variant uncoupled --out " + b.string()).exit_code, 0);
  for (const char* f : {"timeseries.csv", "metrics.json", "scenario.yaml"}) {
    const fs::path rel = fs::path("fig02_free_oscillation") / "uncoupled" / f;
    EXPECT_EQ(test::ReadText(a / rel), test::ReadText(b / rel)) << f;
  }
  // one of Fig. 2's two runs: no figure with an empty panel (docs/figures.md)
  for (const char* f : {"fig02.svg", "fig02.pdf", "fig02.png", "fig02.caption.txt"}) {
    EXPECT_FALSE(fs::exists(a / "fig02_free_oscillation" / f)) << f;
  }
}

struct BadScenario {
  std::string name, yaml, message;
};

// Exit code 2, the documented message, and no output folder at all.
TEST(Cli, BadScenariosFailWithExitCode2AndWriteNothing) {
  const fs::path dir = test::TempDir("cli_bad");
  const std::string model = "model: " + test::SourcePath("models/double_pendulum.xml") + "\n";
  const std::vector<BadScenario> cases = {
      {"unknown_key", model + "stiffness: {law: none}\ncolour: red\n", R"(unknown_key\.yaml:3:1: colour: unknown key)"},
      {"wrong_type", model + "duration: [1]\nstiffness: {law: none}\n", R"(2:11: duration: expected a number)"},
      {"non_pd", model + "stiffness: {law: diagonal, k: [10, -1]}\n", R"(not positive definite)"},
      {"missing_model", "model: missing.xml\nstiffness: {law: none}\n", R"(1:8: model: .*missing\.xml: the model file does not exist)"},
      {"unknown_joint", model + "initial: {qd: {shoulder: 1}}\nstiffness: {law: none}\n",
       R"(initial\.qd\.shoulder: unknown joint)"},
  };
  for (const BadScenario& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path file = dir / (c.name + ".yaml");
    test::WriteText(file, c.yaml);
    const fs::path out = dir / ("out_" + c.name);
    const test::CliResult r = test::RunCli("run " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("error: .*" + c.message))) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "output written for bad input";
  }
  // a bad file among good ones: nothing is run or written
  const fs::path out = dir / "out_mixed";
  const test::CliResult r = test::RunCli("run " + test::SourcePath("scenarios/fig02_free_oscillation.yaml") + " " +
                                         (dir / "non_pd.yaml").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, ShippedPaperScenariosPassCheck) {
  std::string files;
  for (const auto& entry : fs::directory_iterator(test::SourcePath("scenarios"))) {
    if (entry.path().extension() == ".yaml") files += " " + entry.path().string();
  }
  ASSERT_FALSE(files.empty());
  const test::CliResult r = test::RunCli("check" + files);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(" 0 failed"), std::string::npos) << r.output;
}

// `modes` takes any registered law, its parameters by the same field walk as the loader's:
// an explicit matrix diag(50, 50) has the modes of the diagonal law k = 50.
TEST(Cli, ModesTakesAnyRegisteredLawByItsParameters) {
  const std::string model = test::SourcePath("models/double_pendulum.xml");
  const test::CliResult diagonal = test::RunCli("modes " + model + " --stiffness diagonal --k 50 --at 0.3,-0.2 --json");
  const test::CliResult matrix =
      test::RunCli("modes " + model + " --stiffness matrix --param 'K=50,0;0,50' --at 0.3,-0.2 --json");
  ASSERT_EQ(diagonal.exit_code, 0) << diagonal.output;
  ASSERT_EQ(matrix.exit_code, 0) << matrix.output;
  const auto modes = [](const std::string& json) {
    return nlohmann::json::parse(json.substr(json.find('{')))["modes"].dump();
  };
  EXPECT_EQ(modes(diagonal.output), modes(matrix.output));
  const test::CliResult twin =
      test::RunCli("modes " + model + " --stiffness uncoupled_twin --param lambda=50 --param match=diagonal --json");
  EXPECT_EQ(twin.exit_code, 0) << twin.output;
  const test::CliResult unknown = test::RunCli("modes " + model + " --stiffness matrix --param 'K=1,0;0,1' --param k=3");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("--k: the matrix law has no parameter 'k'"), std::string::npos) << unknown.output;
}

TEST(Cli, ModesShowsOneResonanceForScaledInertiaAndTwoForDiagonal) {
  const std::string model = test::SourcePath("models/double_pendulum.xml");
  const test::CliResult coupled =
      test::RunCli("modes " + model + " --stiffness scaled_inertia --lambda 50 --at 0,0 --json");
  ASSERT_EQ(coupled.exit_code, 0) << coupled.output;
  const std::regex omega(R"("omega_rad_s": ([0-9.e+-]+))");
  std::vector<double> omegas;
  for (auto it = std::sregex_iterator(coupled.output.begin(), coupled.output.end(), omega); it != std::sregex_iterator();
       ++it) {
    omegas.push_back(std::stod((*it)[1]));
  }
  ASSERT_EQ(omegas.size(), 2u);
  EXPECT_NEAR(omegas[0], std::sqrt(50), 1e-9);
  EXPECT_NEAR(omegas[1], std::sqrt(50), 1e-9);
  const test::CliResult diagonal = test::RunCli("modes " + model + " --stiffness diagonal --k 50 --at 0,0");
  ASSERT_EQ(diagonal.exit_code, 0);
  EXPECT_NE(diagonal.output.find("5.62"), std::string::npos) << diagonal.output;
  EXPECT_NE(diagonal.output.find("36.05"), std::string::npos) << diagonal.output;
  EXPECT_EQ(test::RunCli("modes " + model + " --stiffness diagonal --k 50 --at 0,0,0").exit_code, 2);
}

}  // namespace
}  // namespace xstiff
