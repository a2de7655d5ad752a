// Numbers and names on the command line and in a scenario's files read strictly (issue 26,
// class 6): full-range integers, no trailing separators, a line that goes somewhere, a
// byte-order mark named as one, an over-long --out refused. Each error names its flag or field,
// exits 2 and writes nothing.
#include <gtest/gtest.h>

#include "batch/run_list.h"
#include "common/errors.h"
#include "hostile_outputs.h"
#include "scenario/replay_file.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

TEST(StrictNumbers, ShardIsTwoIntegersInRange) {
  for (const std::string bad : {"4294967297/2", "1/99999999999", "", "1/2x", " 1/2", "1 /2", "+1/2", "-1/2", "0/2",
                                "3/2", "1/", "/2", "1//2", "1/2/3", "1.0/2", "0x1/2"}) {
    try {
      ParseShard(bad);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard: expected K/N"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(ParseShard("1/2"), std::make_pair(1, 2));
  EXPECT_EQ(ParseShard("7/1000000"), std::make_pair(7, 1000000));
}

TEST(StrictNumbers, TheCliRefusesABadShardBeforeRunningAnything) {
  const fs::path dir = test::TempDir("strict_shard");
  test::WriteText(dir / "s.yaml", test::QuickScenario());
  for (const std::string bad : {"4294967297/2", "1/99999999999", "''"}) {
    const test::CliResult r =
        test::RunCliBounded("batch " + (dir / "s.yaml").string() + " --shard " + bad + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << bad;
  }
}

TEST(StrictNumbers, ModesListsHaveNoEmptyItemAndLambdaIsNamed) {
  const std::string model = test::SourcePath("models/double_pendulum.xml");
  auto refusal = [&](const std::string& flags) {
    const test::CliResult r = test::RunCliBounded("modes " + model + " " + flags, 30);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.output;
    return r.output;
  };
  for (const std::string k : {"50,", ",50", "50,,20", "50,x", "' 50'", "1e309"}) {
    EXPECT_NE(refusal("--stiffness diagonal --k " + k).find("--k"), std::string::npos) << k;
  }
  const std::string lambda = refusal("--lambda 1e309");
  EXPECT_NE(lambda.find("--lambda: '1e309' is not a finite number"), std::string::npos) << lambda;
  EXPECT_NE(refusal("--lambda nan").find("--lambda"), std::string::npos);
  EXPECT_NE(refusal("--stiffness matrix --param 'K=10,2;2,5;'").find("--param K"), std::string::npos);
  // still fine
  EXPECT_EQ(test::RunCliBounded("modes " + model + " --stiffness diagonal --k 50,20", 30).exit_code, 0);
  EXPECT_EQ(test::RunCliBounded("modes " + model + " --lambda 50", 30).exit_code, 0);
}

TEST(StrictNumbers, AGuideLineOfZeroOffsetIsRefusedAtLoad) {
  const fs::path dir = test::TempDir("strict_guide");
  test::WriteText(dir / "g.yaml", "model: " + test::SourcePath("models/panda.xml") +
                                      "\nintegrator: Euler\ninitial: {q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                                      "virtual: {}\nstiffness: {law: scaled_inertia, lambda: 10, joints: [joint1, joint2, joint4]}\n"
                                      "interactions:\n  - guide: {path: line, offset: [0, 0, 0]}\n");
  try {
    LoadScenarioFile((dir / "g.yaml").string());
    ADD_FAILURE() << "a zero offset loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("g.yaml:7:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("interactions[0].guide.offset: expected a non-zero offset"), std::string::npos)
        << e.what();
  }
}

TEST(StrictNumbers, AByteOrderMarkBeforeAReplayHeaderIsNamed) {
  try {
    ParseReplayRows("\xEF\xBB\xBF" + std::string(kReplayHeader) + "\n0.5,link7,0,0,0.1,0,5,0\n", "hand.csv", nullptr);
    ADD_FAILURE() << "a BOM was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hand.csv:1:1: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("UTF-8 byte-order mark"), std::string::npos) << e.what();
  }
}

TEST(StrictNumbers, AnOverLongOutIsRefusedClearly) {
  const fs::path dir = test::TempDir("strict_out");
  test::WriteText(dir / "s.yaml", test::QuickScenario());
  const std::string long_component = (dir / std::string(300, 'o')).string();
  std::string long_path = dir.string();
  while (long_path.size() < 4000) long_path += "/" + std::string(100, 'p');
  for (const std::string& out : {long_component, long_path}) {
    const test::CliResult r = test::RunCliBounded("run " + (dir / "s.yaml").string() + " --out " + out, 30);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bytes long"), std::string::npos) << r.output;
  }
  EXPECT_EQ(fs::directory_iterator(dir)->path().filename(), "s.yaml");  // nothing made
}

TEST(StrictNumbers, AnOverLongVariantNameExitsTwoAndWritesNothing) {
  const fs::path dir = test::TempDir("strict_long_variant");
  test::WriteText(dir / "s.yaml", test::QuickScenario({std::string(254, 'v')}));
  for (const std::string verb : {"run", "check"}) {
    const test::CliResult r = test::RunCliBounded(verb + " " + (dir / "s.yaml").string() + " --out " + (dir / "out").string(), 30);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("bytes long"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("passed"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace xstiff
