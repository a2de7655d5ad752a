// One writer per output folder (issue 26, class 3): `run`, `check --out`, `batch` and `merge`
// hold an advisory lock on --out; a second command given the same folder exits 2 at once with a
// message and writes nothing, so two batches never mix their runs' files (docs/batch.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "batch/output_lock.h"
#include "common/errors.h"
#include "hostile_outputs.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

TEST(OneWriter, ASecondWriterExitsTwoWhileTheFolderIsLocked) {
  const fs::path dir = test::TempDir("one_writer_locked");
  test::WriteText(dir / "s.yaml", test::QuickScenario());
  const OutputLock held((dir / "out").string());  // another writer, in this process
  for (const std::string verb : {"run", "check", "batch"}) {
    const test::CliResult r = test::RunCliBounded(verb + " " + (dir / "s.yaml").string() + " --out " + (dir / "out").string(), 30);
    EXPECT_EQ(r.exit_code, 2) << verb << ": " << r.output;
    EXPECT_NE(r.output.find("another xstiff command (run, check, batch, merge, report or view) is writing into this output folder"),
              std::string::npos)
        << r.output;
  }
  const test::CliResult merge = test::RunCliBounded("merge " + (dir / "s.yaml").string() + " --shards " + dir.string() +
                                                    " --out " + (dir / "out").string(), 30);
  EXPECT_EQ(merge.exit_code, 2) << merge.output;
  // report and view --record write into their folder too
  const test::CliResult report = test::RunCliBounded("report " + (dir / "out").string() + " --scenarios " +
                                                     (dir / "s.yaml").string(), 30);
  EXPECT_EQ(report.exit_code, 2) << report.output;
  EXPECT_NE(report.output.find("another xstiff command"), std::string::npos) << report.output;
  const test::CliResult view = test::RunCliBounded("view " + test::SourcePath("scenarios/fig03_04_push.yaml") +
                                                   " --record " + (dir / "out").string(), 30);
  EXPECT_EQ(view.exit_code, 2) << view.output;
  EXPECT_NE(view.output.find("another xstiff command"), std::string::npos) << view.output;
  EXPECT_TRUE(fs::is_empty(dir / "out"));  // nothing written by any of them
  EXPECT_THROW(OutputLock((dir / "out").string()), InputError);  // a second lock in one process too
}

TEST(OneWriter, TheLockGoesWithItsHolder) {
  const fs::path dir = test::TempDir("one_writer_released");
  test::WriteText(dir / "s.yaml", test::QuickScenario());
  { const OutputLock held((dir / "out").string()); }
  const test::CliResult r = test::RunCliBounded("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string(), 60);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// The race of the issue: two batches into one --out, two scenario files of one `name:`. Each
// either runs alone (exit 0) or is refused (exit 2); whatever ran, every run's folder is one
// run's files, which its completion marker vouches for and a --resume then keeps.
TEST(OneWriter, TwoConcurrentBatchesOfOneNameNeverMixTheirFiles) {
  const fs::path dir = test::TempDir("one_writer_race");
  // same name and variants, different springs and a longer run: the two would write the same folders
  std::string a = test::QuickScenario({"v0", "v1", "v2", "v3"}, "same");
  std::string b = a;
  b.replace(b.find("duration: 0.3"), 13, "duration: 0.5");
  test::WriteText(dir / "a.yaml", a);
  test::WriteText(dir / "b.yaml", b);
  const std::string out = (dir / "out").string();
  for (int attempt = 0; attempt < 3; ++attempt) {
    fs::remove_all(out);
    const std::string cli = std::string(XSTIFF_CLI);
    test::RunShell(
        "cd " + dir.string() + " ; (" + cli + " batch a.yaml --jobs 1 --out out > a.log 2>&1; echo $? > a.rc) & (" + cli +
        " batch b.yaml --jobs 1 --out out > b.log 2>&1; echo $? > b.rc) & wait");
    const int ra = std::stoi(test::ReadText(dir / "a.rc")), rb = std::stoi(test::ReadText(dir / "b.rc"));
    EXPECT_TRUE((ra == 0 || ra == 2) && (rb == 0 || rb == 2)) << ra << " " << rb;
    EXPECT_TRUE(ra == 0 || rb == 0) << test::ReadText(dir / "a.log") << test::ReadText(dir / "b.log");
    for (const auto& [rc, log] : {std::make_pair(ra, "a.log"), std::make_pair(rb, "b.log")}) {
      if (rc == 2) {
        EXPECT_NE(test::ReadText(dir / log).find("another xstiff command"), std::string::npos) << test::ReadText(dir / log);
      }
    }
    // every run's folder holds the files of one run: metrics.json's resolved scenario is its
    // scenario.yaml, and the marker's hashes hold
    for (const std::string v : {"v0", "v1", "v2", "v3"}) {
      const fs::path run = dir / "out" / "same" / v;
      const nlohmann::json metrics = nlohmann::json::parse(test::ReadText(run / "metrics.json"));
      EXPECT_EQ(metrics["provenance"]["resolved_scenario"].get<std::string>(), test::ReadText(run / "scenario.yaml")) << v;
      const nlohmann::json marker = nlohmann::json::parse(test::ReadText(run / "complete.json"));
      for (const auto& f : marker["files"]) {
        EXPECT_EQ(f["fnv1a64"].get<std::string>(), HashHex(test::ReadText(run / f["path"].get<std::string>())))
            << v << "/" << f["path"];
      }
    }
  }
}

}  // namespace
}  // namespace xstiff
