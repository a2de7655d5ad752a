// A run is complete only when all its files are (issue 26, class 2): its completion marker,
// complete.json, names every file with its size and hash, and `--resume` runs again a run whose
// files are missing, cut short or edited, instead of trusting metrics.json alone. Every input
// that shaped a run is in its inputs hash: the model's compiled bytes and a replay's rows.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hostile_outputs.h"
#include "output/provenance.h"
#include "scenario/replay_file.h"
#include "scenario/scenario.h"
#include "scenario/scenario_model.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// A batch of one scenario with two runs, written once; `Resume()` runs it again with --resume.
class ResumeTrust : public ::testing::Test {
 protected:
  void Write(const std::string& name) {
    dir_ = test::TempDir(name);
    test::WriteText(dir_ / "two.yaml", test::QuickScenario({"soft", "stiff"}));
    args_ = "batch " + (dir_ / "two.yaml").string() + " --jobs 1 --out " + out().string();
    const test::CliResult first = test::RunCli(args_);
    ASSERT_EQ(first.exit_code, 0) << first.output;
  }
  fs::path out() const { return dir_ / "out"; }
  fs::path run(const std::string& variant) const { return out() / "two" / variant; }
  std::map<std::string, std::string> Resume() {
    const test::CliResult again = test::RunCliBounded(args_ + " --resume");
    EXPECT_EQ(again.exit_code, 0) << again.output;
    return test::SummaryStatuses(out());
  }

  fs::path dir_;
  std::string args_;
};

TEST_F(ResumeTrust, TheMarkerNamesEveryFileOfTheRunWithItsHash) {
  Write("trust_marker");
  const nlohmann::json marker = nlohmann::json::parse(test::ReadText(run("soft") / "complete.json"));
  std::vector<std::string> listed;
  for (const auto& f : marker["files"]) {
    listed.push_back(f["path"]);
    EXPECT_EQ(f["bytes"].get<std::uintmax_t>(), fs::file_size(run("soft") / f["path"].get<std::string>()));
    EXPECT_EQ(f["fnv1a64"].get<std::string>(), HashHex(test::ReadText(run("soft") / f["path"].get<std::string>())));
  }
  const std::vector<std::string> expected = {"ee_path.png", "metrics.json", "phase_portrait.png", "scenario.yaml",
                                             "timeseries.csv", "timeseries.png"};
  EXPECT_EQ(listed, expected);
  // untouched: both kept
  const auto statuses = Resume();
  EXPECT_EQ(statuses.at("two/soft"), "skipped");
  EXPECT_EQ(statuses.at("two/stiff"), "skipped");
}

TEST_F(ResumeTrust, ATimeSeriesCutToItsHeaderIsRunAgain) {
  Write("trust_cut_csv");
  const std::string before = test::ReadText(run("soft") / "timeseries.csv");
  test::WriteText(run("soft") / "timeseries.csv", before.substr(0, before.find('\n') + 1));
  const auto statuses = Resume();
  EXPECT_EQ(statuses.at("two/soft"), "passed");  // run again (was: trusted, then "trajectory is empty")
  EXPECT_EQ(statuses.at("two/stiff"), "skipped");
  EXPECT_EQ(test::ReadText(run("soft") / "timeseries.csv"), before);
}

TEST_F(ResumeTrust, AValueEditedInMetricsJsonWithItsProvenanceIntactIsRunAgain) {
  Write("trust_edited_metric");
  nlohmann::ordered_json metrics = nlohmann::ordered_json::parse(test::ReadText(run("stiff") / "metrics.json"));
  std::string name;
  for (const auto& [key, value] : metrics["metrics"].items()) {
    if (name.empty() && value.is_number()) name = key;
  }
  ASSERT_FALSE(name.empty());
  const double original = metrics["metrics"][name].get<double>();
  metrics["metrics"][name] = 12345.678;  // provenance (resolved_hash, inputs_hash) untouched
  test::WriteText(run("stiff") / "metrics.json", metrics.dump(2) + "\n");
  const auto statuses = Resume();
  EXPECT_EQ(statuses.at("two/stiff"), "passed");
  const nlohmann::json again = nlohmann::json::parse(test::ReadText(run("stiff") / "metrics.json"));
  EXPECT_EQ(again["metrics"][name].get<double>(), original);
  EXPECT_EQ(test::ReadText(out() / "two" / "comparison.json").find("12345.678"), std::string::npos);
}

TEST_F(ResumeTrust, FiguresMissingAfterAKillBetweenMetricsAndFiguresAreDrawnAgain) {
  Write("trust_missing_png");
  // a run killed after metrics.json, before its figures: the PNGs and the marker absent
  fs::remove(run("soft") / "ee_path.png");
  fs::remove(run("soft") / "timeseries.png");
  fs::remove(run("soft") / "complete.json");
  fs::remove(run("stiff") / "phase_portrait.png");  // marker kept: it names the missing file
  const auto statuses = Resume();
  EXPECT_EQ(statuses.at("two/soft"), "passed");
  EXPECT_EQ(statuses.at("two/stiff"), "passed");
  for (const char* png : {"ee_path.png", "timeseries.png", "phase_portrait.png"}) {
    EXPECT_TRUE(fs::is_regular_file(run("soft") / png)) << png;
    EXPECT_TRUE(fs::is_regular_file(run("stiff") / png)) << png;
  }
}

TEST_F(ResumeTrust, AFileOfAnotherRunPutInTheFolderIsNotTrusted) {
  Write("trust_mixed");
  fs::copy_file(run("stiff") / "phase_portrait.png", run("soft") / "phase_portrait.png",
                fs::copy_options::overwrite_existing);
  const auto statuses = Resume();
  EXPECT_EQ(statuses.at("two/soft"), "passed");
  EXPECT_EQ(statuses.at("two/stiff"), "skipped");
}

// A replay's hand.csv shapes the run but the resolved scenario keeps only its name: its rows are
// in the inputs hash, so an edited file makes the run stale; a scenario without one keeps the
// hash of its model's bytes alone (outputs of every other run unchanged).
TEST(InputsHash, AReplayFilesRowsAreInTheHash) {
  const fs::path dir = test::TempDir("trust_replay_hash");
  test::WriteText(dir / "s.yaml", "model: " + test::SourcePath("models/panda.xml") +
                                      "\nintegrator: Euler\ninitial: {q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                                      "virtual: {}\nstiffness: {law: scaled_inertia, lambda: 10, joints: [joint1, joint2, joint4]}\n"
                                      "interactions:\n  - replay: {file: hand.csv}\n");
  auto hash = [&](const std::string& force) {
    test::WriteText(dir / "hand.csv", std::string(kReplayHeader) + "\n0.5,link7,0,0,0.1,0," + force + ",0\n0.7,link7,0,0,0.1,0,0,0\n");
    return InputsHash(LoadScenarioFile((dir / "s.yaml").string()).variants[0]);
  };
  const std::string five = hash("5");
  EXPECT_EQ(hash("5"), five);
  EXPECT_NE(hash("6"), five);

  const Scenario plain = LoadScenarioFile(test::SourcePath("scenarios/fig02_free_oscillation.yaml")).variants[0];
  EXPECT_EQ(InputsHash(plain), InputsHash(PreparedModelOf(plain)->files));
}

// An include spelt as MuJoCo 2.2.2 still reads it — `<Include>`, a name with a character
// reference — is among the bytes compiled, so editing the included file changes the hash.
TEST(InputsHash, AnIncludeSpeltAnyWayMujocoReadsIsHashed) {
  const fs::path dir = test::TempDir("trust_include_spelling");
  fs::create_directories(dir / "model");
  const std::string body = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
  test::WriteText(dir / "s.yaml", "model: model/main.xml\nduration: 0.2\ninitial: {q: [0.3, -0.2]}\n"
                                  "stiffness: {law: diagonal, k: [20, 20]}\n");
  for (const std::string include : {"<Include file=\"body.xml\"/>", "<include file=\"body&#46;xml\"/>"}) {
    test::WriteText(dir / "model" / "main.xml", "<mujoco model=\"p\">\n  " + include + "\n</mujoco>\n");
    test::WriteText(dir / "model" / "body.xml", body);
    const std::string before = InputsHash(LoadScenarioFile((dir / "s.yaml").string()).variants[0]);
    std::string heavier = body;
    heavier.replace(heavier.find("mass=\"5\""), 8, "mass=\"6\"");
    test::WriteText(dir / "model" / "body.xml", heavier);
    EXPECT_NE(InputsHash(LoadScenarioFile((dir / "s.yaml").string()).variants[0]), before) << include;
  }
}

}  // namespace
}  // namespace xstiff
