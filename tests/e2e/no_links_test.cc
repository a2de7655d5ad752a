// Nothing is followed out of an output folder (issue 26, class 4): a link planted in a shard's
// run folder, a `loop -> ..`, a run folder that is itself a link, a link where a writer makes a
// folder — `merge` and the writers refuse each with exit 2 and a message naming it, never a raw
// filesystem error, and copy or write nothing through it.
#include <gtest/gtest.h>

#include "hostile_outputs.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

class NoLinks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    test::WriteText(dir_ / "two.yaml", test::QuickScenario({"soft", "stiff"}));
    test::WriteText(dir_ / "outside.txt", "a file outside every output folder\n");
    fs::create_directories(dir_ / "elsewhere");
  }
  test::CliResult Batch(const std::string& out, const std::string& flags = "") {
    return test::RunCliBounded("batch " + (dir_ / "two.yaml").string() + " --jobs 1 --out " + (dir_ / out).string() + flags, 60);
  }
  test::CliResult Merge() {
    return test::RunCliBounded("merge " + (dir_ / "two.yaml").string() + " --shards " + (dir_ / "shard").string() +
                                   " --out " + (dir_ / "merged").string(),
                               60);
  }
  static void ExpectRefused(const test::CliResult& r, const std::string& link) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(link + " is a symbolic link inside the"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("follows no link out of it"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("filesystem error"), std::string::npos) << r.output;
  }
  fs::path dir_;
};

TEST_F(NoLinks, MergeRefusesALinkPlantedInAShardsRunFolder) {
  ASSERT_EQ(Batch("shard", " --shard 1/1").exit_code, 0);
  const fs::path link = dir_ / "shard" / "two" / "soft" / "notes.txt";
  fs::create_symlink(dir_ / "outside.txt", link);
  ExpectRefused(Merge(), link.string());
  EXPECT_FALSE(fs::exists(dir_ / "merged"));  // nothing copied, not even the folder the lock made
}

TEST_F(NoLinks, MergeRefusesALoopLink) {
  ASSERT_EQ(Batch("shard", " --shard 1/1").exit_code, 0);
  const fs::path link = dir_ / "shard" / "two" / "loop";
  fs::create_directory_symlink("..", link);
  ExpectRefused(Merge(), link.string());
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
}

TEST_F(NoLinks, MergeRefusesAShardMarkerThatIsALink) {
  ASSERT_EQ(Batch("shard", " --shard 1/1").exit_code, 0);
  const fs::path marker = dir_ / "shard" / "shard.json";
  fs::rename(marker, dir_ / "elsewhere" / "shard.json");
  fs::create_symlink(dir_ / "elsewhere" / "shard.json", marker);
  ExpectRefused(Merge(), marker.string());
}

TEST_F(NoLinks, ARunFolderThatIsALinkIsNotWrittenThrough) {
  fs::create_directories(dir_ / "out" / "two");
  fs::create_directory_symlink(dir_ / "elsewhere", dir_ / "out" / "two" / "soft");
  ExpectRefused(Batch("out"), (dir_ / "out" / "two" / "soft").string());
  EXPECT_TRUE(fs::is_empty(dir_ / "elsewhere"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "two" / "stiff"));  // refused before any run
}

TEST_F(NoLinks, AScenarioFolderOrAFramesFolderThatIsALinkIsNotWrittenThrough) {
  fs::create_directories(dir_ / "out");
  fs::create_directory_symlink(dir_ / "elsewhere", dir_ / "out" / "two");
  ExpectRefused(Batch("out"), (dir_ / "out" / "two").string());
  fs::remove(dir_ / "out" / "two");
  fs::create_directories(dir_ / "out" / "two" / "soft");
  fs::create_directory_symlink(dir_ / "elsewhere", dir_ / "out" / "two" / "soft" / "frames");
  ExpectRefused(Batch("out", " --render"), (dir_ / "out" / "two" / "soft" / "frames").string());
  EXPECT_TRUE(fs::is_empty(dir_ / "elsewhere"));
}

TEST_F(NoLinks, ResumeRefusesALinkedMetricsFile) {
  ASSERT_EQ(Batch("out").exit_code, 0);
  const fs::path metrics = dir_ / "out" / "two" / "stiff" / "metrics.json";
  fs::rename(metrics, dir_ / "elsewhere" / "metrics.json");
  fs::create_symlink(dir_ / "elsewhere" / "metrics.json", metrics);
  ExpectRefused(Batch("out", " --resume"), metrics.string());
}

TEST_F(NoLinks, TheOutputFolderItselfMayBeALinkTheUserNamed) {
  fs::create_directory_symlink(dir_ / "elsewhere", dir_ / "out");
  const test::CliResult r = Batch("out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "elsewhere" / "two" / "soft" / "metrics.json"));
}

}  // namespace
}  // namespace xstiff

namespace xstiff {
namespace {

// `report DIR` writes into DIR like the other writers: it takes DIR's lock and reads nothing
// through a link below it.
TEST(NoLinksReport, ReportRefusesALinkInTheOutputFolder) {
  const std::filesystem::path dir = test::TempDir("no_links_report");
  test::WriteText(dir / "two.yaml", test::QuickScenario({"soft", "stiff"}));
  test::WriteText(dir / "outside.json", "{}\n");
  ASSERT_EQ(test::RunCliBounded("batch " + (dir / "two.yaml").string() + " --jobs 1 --out " + (dir / "out").string(), 60)
                .exit_code,
            0);
  const std::string report = "report " + (dir / "out").string() + " --scenarios " + (dir / "two.yaml").string();
  EXPECT_EQ(test::RunCliBounded(report, 60).exit_code, 0);
  const std::filesystem::path link = dir / "out" / "two" / "soft" / "extra.json";
  std::filesystem::create_symlink(dir / "outside.json", link);
  const test::CliResult r = test::RunCliBounded(report, 60);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(link.string() + " is a symbolic link inside the"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace xstiff
