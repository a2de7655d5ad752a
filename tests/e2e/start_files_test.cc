// The solved starts of an optimal-control run kept as files (output/start_files.h): exact round
// trip, and never used for another scenario or from a broken file.
#include "output/start_files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <cstring>
#include <limits>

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

StartSolution AwkwardSolution() {
  StartSolution s;
  s.stats.status = 1;
  s.stats.status_name = "Solved_To_Acceptable_Level";
  s.stats.success = true;
  s.stats.iterations = 17;
  s.stats.objective = -0.1 - 1e-17;
  s.stats.ee_speed = 1.0 / 3.0;
  s.stats.constraint_violation = std::numeric_limits<double>::denorm_min();
  s.stats.seed = std::numeric_limits<std::uint64_t>::max();
  s.stats.wall_time = 2.5;  // not kept: files are the same whoever solved them
  s.z = Eigen::VectorXd::LinSpaced(7, -1, 1) * M_PI;
  s.z[3] = -0.0;
  return s;
}

TEST(StartFiles, RoundTripIsExactAndHoldsNoWallTime) {
  const fs::path dir = test::TempDir("start_files_round_trip");
  const Scenario s = ThrowScenario(dir, 10);
  const VariantFolder folder((dir / "out").string());
  const StartSolution written = AwkwardSolution();
  WriteStartFile(folder, s, 1, written);
  const std::optional<StartSolution> read = ReadStartFile(folder, s, 1);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->stats.status_name, written.stats.status_name);
  EXPECT_EQ(read->stats.iterations, 17);
  EXPECT_EQ(read->stats.objective, written.stats.objective);
  EXPECT_EQ(read->stats.ee_speed, written.stats.ee_speed);
  EXPECT_EQ(read->stats.constraint_violation, written.stats.constraint_violation);
  EXPECT_EQ(read->stats.seed, written.stats.seed);
  EXPECT_EQ(read->stats.wall_time, 0);
  ASSERT_EQ(read->z.size(), written.z.size());
  for (int i = 0; i < written.z.size(); ++i) {
    EXPECT_EQ(std::memcmp(&read->z[i], &written.z[i], sizeof(double)), 0) << i;  // -0.0 too
  }
  const std::string first = test::ReadText(StartFile(folder, 1));
  StartSolution slower = written;
  slower.stats.wall_time = 99;
  WriteStartFile(folder, s, 1, slower);
  EXPECT_EQ(test::ReadText(StartFile(folder, 1)), first);
  EXPECT_FALSE(ReadStartFile(folder, s, 0));  // another start: no file
}

TEST(StartFiles, AStartOfAnotherScenarioOrABrokenFileIsNotUsed) {
  const fs::path dir = test::TempDir("start_files_stale");
  const Scenario s = ThrowScenario(dir, 10);
  const Scenario other = ThrowScenario(dir, 20);  // another K: another problem
  const VariantFolder folder((dir / "out").string());
  WriteStartFile(folder, s, 0, AwkwardSolution());
  EXPECT_TRUE(ReadStartFile(folder, s, 0));
  EXPECT_FALSE(ReadStartFile(folder, other, 0));
  fs::copy_file(StartFile(folder, 0), StartFile(folder, 1));  // start 0's file under start 1's name
  EXPECT_FALSE(ReadStartFile(folder, s, 1));

  std::string text = test::ReadText(StartFile(folder, 0));
  test::WriteText(StartFile(folder, 0), text.substr(0, text.size() / 2));  // cut short
  EXPECT_FALSE(ReadStartFile(folder, s, 0));
  fs::remove(StartFile(folder, 0));
  ASSERT_EQ(::mkfifo(StartFile(folder, 0).c_str(), 0600), 0);  // would block a plain open
  EXPECT_FALSE(ReadStartFile(folder, s, 0));

  // the store loads only when asked to reuse
  WriteStartFile(folder, s, 1, AwkwardSolution());
  EXPECT_FALSE(StartFileStore(folder, s, false).load);
  EXPECT_TRUE(StartFileStore(folder, s, true).load(1));
  RemoveStartFiles(folder);
  EXPECT_FALSE(fs::exists(folder.Starts()));
}

}  // namespace
}  // namespace xstiff
