// `--resume` and `merge` on mutated output folders (issue 26, class 7), as the CLI fuzzer does
// for arguments: a batch's folder is written once, then copies of it are cut, edited, deleted
// from or given links, with a local generator of fixed seed. Each command must either redo the
// run (its files then as a fresh run writes them: the completion marker holds) or exit 2 with
// a message; never trust a changed file, crash (a signal, exit 1 from an exception) or hang.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <random>

#include "hostile_outputs.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> FilesUnder(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (fs::is_regular_file(e.symlink_status()) && e.path().filename() != "summary.json" && e.path().filename() != "summary.md" &&
        e.path().filename() != "shard.json") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// One mutation of the folder, picked by `rng`; returns what it did, for the failure message.
std::string Mutate(const fs::path& root, const fs::path& outside, std::mt19937& rng) {
  const std::vector<fs::path> files = FilesUnder(root);
  const fs::path f = files[rng() % files.size()];
  const std::string bytes = test::ReadText(f);
  switch (rng() % 6) {
    case 0: {  // cut short
      const size_t keep = bytes.empty() ? 0 : rng() % bytes.size();
      test::WriteText(f, bytes.substr(0, keep));
      return "cut " + f.string() + " to " + std::to_string(keep);
    }
    case 1: {  // one byte changed
      std::string edited = bytes;
      if (edited.empty()) edited = "x";
      edited[rng() % edited.size()] ^= static_cast<char>(1 + rng() % 255);
      test::WriteText(f, edited);
      return "edited a byte of " + f.string();
    }
    case 2:
      fs::remove(f);
      return "deleted " + f.string();
    case 3:  // a link to a file outside in its place
      fs::remove(f);
      fs::create_symlink(outside, f);
      return "linked " + f.string() + " outside";
    case 4:  // a loop beside it
      if (!fs::exists(fs::symlink_status(f.parent_path() / "loop"))) fs::create_directory_symlink("..", f.parent_path() / "loop");
      return "loop in " + f.parent_path().string();
    default: {  // a file of the other run in its place
      const fs::path other = files[rng() % files.size()];
      if (other.filename() == f.filename() && other != f) fs::copy_file(other, f, fs::copy_options::overwrite_existing);
      else test::WriteText(f, bytes + "\n");
      return "replaced " + f.string();
    }
  }
}

// Every run folder under root that has a marker: the marker holds for its files.
void ExpectMarkersHold(const fs::path& root, const std::string& what) {
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().filename() != "complete.json") continue;
    const nlohmann::json marker = nlohmann::json::parse(test::ReadText(e.path()));
    for (const auto& f : marker["files"]) {
      const fs::path file = e.path().parent_path() / f["path"].get<std::string>();
      EXPECT_FALSE(fs::is_symlink(file)) << what << ": " << file;
      EXPECT_EQ(HashHex(test::ReadText(file)), f["fnv1a64"].get<std::string>()) << what << ": " << file;
    }
  }
}

TEST(OutputMutationFuzz, ResumeAndMergeRedoOrRefuseNeverTrust) {
  const fs::path dir = test::TempDir("mutation_fuzz");
  test::WriteText(dir / "two.yaml", test::QuickScenario({"soft", "stiff"}));
  test::WriteText(dir / "outside.txt", "outside\n");
  const std::string scenario = (dir / "two.yaml").string();
  ASSERT_EQ(test::RunCli("batch " + scenario + " --jobs 1 --shard 1/1 --out " + (dir / "pristine").string()).exit_code, 0);
  // fixed: the same mutations every run; a longer campaign sets XSTIFF_MUTATION_SEED and
  // XSTIFF_MUTATION_ROUNDS (docs/reliability.md gives one)
  const char* seed = std::getenv("XSTIFF_MUTATION_SEED");
  const char* rounds = std::getenv("XSTIFF_MUTATION_ROUNDS");
  std::mt19937 rng(seed ? static_cast<unsigned>(std::stoul(seed)) : 26u);
  const int kRounds = rounds ? std::stoi(rounds) : 30;
  for (int round = 0; round < kRounds; ++round) {
    const fs::path work = dir / "work", merged = dir / "merged";
    fs::remove_all(work);
    fs::remove_all(merged);
    fs::copy(dir / "pristine", work, fs::copy_options::recursive);
    std::string what = Mutate(work, dir / "outside.txt", rng);
    if (rng() % 2) what += "; " + Mutate(work, dir / "outside.txt", rng);
    SCOPED_TRACE("round " + std::to_string(round) + ": " + what);

    const test::CliResult merge = test::RunCliBounded("merge " + scenario + " --shards " + work.string() + " --out " +
                                                          merged.string(), 60);
    // 1: a run the shard has no complete outputs of is "not run" (the summary says which)
    EXPECT_TRUE(merge.exit_code == 0 || merge.exit_code == 1 || merge.exit_code == 2) << merge.output;
    if (merge.exit_code == 2) {
      EXPECT_NE(merge.output.find("error: "), std::string::npos) << merge.output;
    }
    if (merge.exit_code == 1) {
      for (const auto& [run, status] : test::SummaryStatuses(merged)) EXPECT_NE(status, "error") << run << ": " << merge.output;
    }
    if (fs::exists(merged)) ExpectMarkersHold(merged, "merge");

    const test::CliResult resume = test::RunCliBounded("batch " + scenario + " --jobs 1 --resume --out " + work.string(), 60);
    EXPECT_TRUE(resume.exit_code == 0 || resume.exit_code == 2) << resume.output;
    if (resume.exit_code == 2) {
      EXPECT_NE(resume.output.find("error: "), std::string::npos) << resume.output;
      continue;
    }
    ExpectMarkersHold(work, "resume");
    // after a resume every run is complete again: same files as the pristine folder
    for (const std::string v : {"soft", "stiff"}) {
      for (const char* name : {"metrics.json", "timeseries.csv", "ee_path.png", "timeseries.png", "phase_portrait.png"}) {
        EXPECT_EQ(test::ReadText(work / "two" / v / name), test::ReadText(dir / "pristine" / "two" / v / name)) << v << "/" << name;
      }
      // the marker itself as JSON: white space added to it changes nothing it says
      EXPECT_EQ(nlohmann::json::parse(test::ReadText(work / "two" / v / "complete.json")),
                nlohmann::json::parse(test::ReadText(dir / "pristine" / "two" / v / "complete.json")))
          << v;
    }
  }
}

}  // namespace
}  // namespace xstiff
