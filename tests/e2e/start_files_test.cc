// The solved parts of a run kept as files (output/part_files.h), here a throw's solver starts:
// exact round trip, no wall time, and never used for another scenario, from a broken file, or
// when the values are not the problem's (a tampered start).
#include "output/part_files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>
#include <filesystem>

#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

Scenario ThrowScenario(const fs::path& dir, double lambda) {
  const fs::path file = dir / ("throw_" + std::to_string(static_cast<int>(lambda)) + ".yaml");
  test::WriteText(file, "name: throw\nmodel: " + test::SourcePath("models/double_pendulum.xml") +
                            "\ninitial: {q: [0, 0]}\nstiffness: {law: scaled_inertia, lambda: " +
                            std::to_string(lambda) +
                            ", mode: fixed}\noptimal_control: {T: 0.4, N: 5, theta_dot_max: 2, multistart: 2}\n");
  return LoadScenarioFile(file.string()).variants.front();
}

// start 1 of the scenario, solved (N = 5: a fraction of a second)
PartResult Solved(const Scenario& s) { return KindOf(s).parts.solve(s, 1).result; }

TEST(StartFiles, RoundTripIsExactAndHoldsNoWallTime) {
  const fs::path dir = test::TempDir("start_files_round_trip");
  const Scenario s = ThrowScenario(dir, 10);
  const VariantFolder folder((dir / "out").string());
  const PartResult written = Solved(s);
  EXPECT_FALSE(written.contains("wall_time"));  // files are the same whoever solved them
  WritePartFile(folder, s, 1, written);
  EXPECT_EQ(PartFile(folder, s, 1), (dir / "out" / "starts" / "start_1.json").string());
  const std::optional<PartResult> read = ReadPartFile(folder, s, 1);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->dump(), written.dump());
  const std::vector<double> a = written.at("z").get<std::vector<double>>(), b = read->at("z").get<std::vector<double>>();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0) << i;  // bit for bit
  const std::string first = test::ReadText(PartFile(folder, s, 1));
  WritePartFile(folder, s, 1, Solved(s));  // solved again: the same bytes
  EXPECT_EQ(test::ReadText(PartFile(folder, s, 1)), first);
  EXPECT_FALSE(ReadPartFile(folder, s, 0));  // another start: no file
}

TEST(StartFiles, AStartOfAnotherScenarioOrABrokenFileIsNotUsed) {
  const fs::path dir = test::TempDir("start_files_stale");
  const Scenario s = ThrowScenario(dir, 10);
  const Scenario other = ThrowScenario(dir, 20);  // another K: another problem
  const VariantFolder folder((dir / "out").string());
  const PartResult solved = Solved(s);
  WritePartFile(folder, s, 0, solved);
  EXPECT_TRUE(ReadPartFile(folder, s, 0));
  EXPECT_FALSE(ReadPartFile(folder, other, 0));
  fs::copy_file(PartFile(folder, s, 0), PartFile(folder, s, 1));  // start 0's file under start 1's name
  EXPECT_FALSE(ReadPartFile(folder, s, 1));

  std::string text = test::ReadText(PartFile(folder, s, 0));
  test::WriteText(PartFile(folder, s, 0), text.substr(0, text.size() / 2));  // cut short
  EXPECT_FALSE(ReadPartFile(folder, s, 0));
  fs::remove(PartFile(folder, s, 0));
  ASSERT_EQ(::mkfifo(PartFile(folder, s, 0).c_str(), 0600), 0);  // would block a plain open
  EXPECT_FALSE(ReadPartFile(folder, s, 0));

  // the store loads only when asked to reuse
  WritePartFile(folder, s, 1, solved);
  EXPECT_FALSE(PartFileStore(folder, s, false).load);
  EXPECT_TRUE(PartFileStore(folder, s, true).load(1));
  RemovePartFiles(folder, s);
  EXPECT_FALSE(fs::exists(PartFolder(folder, s)));
}

// Valid hashes, absurd values: the kind's plausibility check (run_kinds.h RunParts::plausible)
// refuses them, so a tampered file is solved again instead of picked as the best start.
TEST(StartFiles, AStartWithValidHashesButValuesNotTheProblemsIsNotUsed) {
  const fs::path dir = test::TempDir("start_files_tampered");
  const Scenario s = ThrowScenario(dir, 10);
  const VariantFolder folder((dir / "out").string());
  const PartResult solved = Solved(s);
  auto refused = [&](const std::function<void(PartResult&)>& edit) {
    PartResult j = solved;
    edit(j);
    WritePartFile(folder, s, 1, j);
    return !ReadPartFile(folder, s, 1);
  };
  EXPECT_FALSE(refused([](PartResult&) {}));
  EXPECT_TRUE(refused([](PartResult& j) { j["objective"] = -1e300; }));
  EXPECT_TRUE(refused([](PartResult& j) { j["ee_speed"] = 1e6; }));
  EXPECT_TRUE(refused([](PartResult& j) {
    std::vector<double> z = j["z"].get<std::vector<double>>();
    for (double& v : z) v *= 1e6;
    j["z"] = z;
  }));
  EXPECT_TRUE(refused([](PartResult& j) { j["z"].erase(0); }));         // another size
  EXPECT_TRUE(refused([](PartResult& j) { j["z"][0] = nullptr; }));     // a NaN, as JSON writes it
  EXPECT_TRUE(refused([](PartResult& j) { j.erase("constraint_violation"); }));
}

}  // namespace
}  // namespace xstiff
