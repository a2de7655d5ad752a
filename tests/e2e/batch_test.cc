// xstiff batch: thread-count independence, shards + merge, resume (on the scenario and on the
// model files), divergence, interruption.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <sstream>

#include <thread>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// A scenario file with `count` short variants (diagonal springs of growing k), one of which
// diverges when `with_divergence` (explicit Euler at ωh ≫ 1).
// A double-pendulum throw scenario: the model and the initial state, then `rest`.
std::string DoublePendulumThrow(const std::string& rest) {
  return "model: " + test::SourcePath("models/double_pendulum.xml") + "\ninitial: {q: [0, 0]}\n" + rest;
}

std::string ManyVariants(int count, double duration, bool with_divergence) {
  std::string yaml = "model: " + test::SourcePath("models/double_pendulum.xml") + "\nduration: " +
                     std::to_string(duration) + "\ninitial: {qd: [1, -1]}\nvariants:\n";
  for (int i = 0; i < count; ++i) {
    yaml += "  k" + std::to_string(i) + ":\n    stiffness: {law: diagonal, k: " + std::to_string(10 + 5 * i) +
            "}\n    expect: {freq_spread: {min: 0.1}}\n";
  }
  if (with_divergence) yaml += "  blows_up:\n    integrator: Euler\n    stiffness: {law: diagonal, k: 1.0e12}\n";
  return yaml;
}

std::vector<fs::path> OutputFiles(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && e.path().filename() != "summary.json" && e.path().filename() != "summary.md") {
      files.push_back(fs::relative(e.path(), root));
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

void ExpectSameFiles(const fs::path& a, const fs::path& b) {
  const auto files = OutputFiles(a);
  ASSERT_EQ(files, OutputFiles(b));
  ASSERT_FALSE(files.empty());
  for (const fs::path& f : files) EXPECT_EQ(test::ReadText(a / f), test::ReadText(b / f)) << f;
}

TEST(Batch, OutputsDoNotDependOnTheNumberOfJobs) {
  const fs::path dir = test::TempDir("batch_jobs");
  test::WriteText(dir / "many.yaml", ManyVariants(6, 2, false));
  const std::string files = (dir / "many.yaml").string() + " " + test::SourcePath("scenarios/fig02_free_oscillation.yaml");
  ASSERT_EQ(test::RunCli("batch " + files + " --jobs 1 --out " + (dir / "j1").string()).exit_code, 0);
  ASSERT_EQ(test::RunCli("batch " + files + " --jobs 8 --out " + (dir / "j8").string()).exit_code, 0);
  ExpectSameFiles(dir / "j1", dir / "j8");
}

// With two jobs the throws are solved in `xstiff worker` processes (Ipopt in parallel), with
// one in the batch's own threads: the outputs must be the same bytes either way.
TEST(Batch, OptimalControlRunsInWorkerProcessesGiveTheSameOutputsAsInProcess) {
  const fs::path dir = test::TempDir("batch_workers");
  test::WriteText(dir / "throw.yaml", DoublePendulumThrow(R"(optimal_control: {T: 0.4, N: 20, theta_dot_max: 2, multistart: 2, guess: random, seed: 3}
variants:
  c: {stiffness: {law: scaled_inertia, lambda: 10, mode: fixed}}
  u: {stiffness: {law: diagonal, k: 10}}
sweep:
  lambda: {values: [10, 40], set: {c: stiffness.lambda, u: stiffness.k}}
)"));
  const std::string file = (dir / "throw.yaml").string();
  fs::create_directories(dir / "tmp");
  struct TmpDirFor {  // the workers' scratch folders go here, checked below
    explicit TmpDirFor(const fs::path& p) { ::setenv("TMPDIR", p.c_str(), 1); }
    ~TmpDirFor() { ::unsetenv("TMPDIR"); }
  } scratch(dir / "tmp");
  const test::CliResult one = test::RunCli("batch " + file + " --jobs 1 --out " + (dir / "j1").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const test::CliResult two = test::RunCli("batch " + file + " --jobs 2 --out " + (dir / "j2").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  ExpectSameFiles(dir / "j1", dir / "j2");
  EXPECT_TRUE(fs::exists(dir / "j2" / "throw" / "u_lambda=40" / "timeseries.png"));
  // each start kept, the same bytes from a worker process as in process
  EXPECT_TRUE(fs::exists(dir / "j2" / "throw" / "u_lambda=40" / "starts" / "start_1.json"));
  EXPECT_FALSE(fs::exists(dir / "j2" / "throw" / "u_lambda=40" / "starts" / "start_2.json"));
  EXPECT_TRUE(fs::is_empty(dir / "tmp"));  // no worker scratch folder left behind
}

// The pids of the running children of `parent` whose command line contains `word`.
std::vector<pid_t> ChildrenRunning(pid_t parent, const std::string& word) {
  std::vector<pid_t> found;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(test::ReadText(e.path() / "stat"));
    std::string pid, comm, state;
    pid_t ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    std::string cmdline = test::ReadText(e.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (ppid == parent && cmdline.find(word) != std::string::npos) found.push_back(std::stoi(name));
  }
  return found;
}

// A worker process that dies (here SIGKILL, standing in for a crash inside the solver) costs
// its own run only: the batch reports it as an error with the signal and runs the rest.
TEST(Batch, AKilledWorkerProcessFailsItsRunAloneWithTheSignal) {
  const fs::path dir = test::TempDir("batch_killed_worker");
  test::WriteText(dir / "throw.yaml", DoublePendulumThrow(R"(stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
optimal_control: {T: 1.0, N: 100, theta_dot_max: 2, multistart: 40, guess: random, seed: 1}
)"));
  test::WriteText(dir / "many.yaml", ManyVariants(3, 1, false));
  const std::string command = std::string(XSTIFF_CLI) + " batch " + (dir / "throw.yaml").string() + " " +
                              (dir / "many.yaml").string() + " --jobs 2 --out " + (dir / "out").string();
  const pid_t batch = ::fork();
  ASSERT_GE(batch, 0);
  if (batch == 0) {
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::vector<pid_t> workers;
  for (int i = 0; i < 600 && workers.empty(); ++i) {  // up to 60 s on a loaded machine
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    workers = ChildrenRunning(batch, " worker ");
  }
  // the throw's 40 starts are tasks of their own: one or two of its workers run at a time
  ASSERT_FALSE(workers.empty()) << "no worker process appeared";
  ::kill(workers.front(), SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(batch, &status, 0), batch);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string summary = test::ReadText(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"error\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("was killed by signal 9"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"passed\""), std::string::npos) << summary;  // the others ran
  EXPECT_FALSE(fs::exists(dir / "out" / "throw" / "default" / "metrics.json"));
}

TEST(Batch, WorkerVerbRejectsAnUnknownVariant) {
  const test::CliResult r =
      test::RunCli("worker " + test::SourcePath("scenarios/fig02_free_oscillation.yaml") + " --variant ghost --out /nonexistent");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no variant named 'ghost'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists("/nonexistent"));
}

TEST(Batch, MergedShardsEqualASingleMachineRun) {
  const fs::path dir = test::TempDir("batch_shards");
  test::WriteText(dir / "many.yaml", ManyVariants(5, 1, false));
  const std::string file = (dir / "many.yaml").string();
  ASSERT_EQ(test::RunCli("batch " + file + " --out " + (dir / "single").string()).exit_code, 0);
  ASSERT_EQ(test::RunCli("batch " + file + " --shard 1/2 --out " + (dir / "s1").string()).exit_code, 0);
  ASSERT_EQ(test::RunCli("batch " + file + " --shard 2/2 --out " + (dir / "s2").string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "s1" / "many" / "comparison.json"));  // a shard sees part of it
  const test::CliResult merged = test::RunCli("merge " + file + " --shards " + (dir / "s1").string() + " " +
                                              (dir / "s2").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  ExpectSameFiles(dir / "single", dir / "merged");
  EXPECT_EQ(test::RunCli("batch " + file + " --shard 3/2 --out " + (dir / "bad").string()).exit_code, 2);
}

// The starts of a multistart throw are shard units of their own (run_list.h ShardUnits): each
// shard solves its share, `merge` finishes the run from the starts, and the merged folder is
// the single machine's, byte for byte. A missing shard is named by the start it owed.
TEST(Batch, ThrowStartsSpreadOverShardsMergeToASingleMachineRun) {
  const fs::path dir = test::TempDir("batch_shard_starts");
  test::WriteText(dir / "throw.yaml", DoublePendulumThrow(R"(optimal_control: {T: 0.4, N: 20, theta_dot_max: 2, multistart: 3, guess: random, seed: 3}
variants:
  c: {stiffness: {law: scaled_inertia, lambda: 10, mode: fixed}}
  u: {stiffness: {law: diagonal, k: 10}}
)"));
  const std::string file = (dir / "throw.yaml").string();
  auto shard = [&](const std::string& which, const std::string& extra) {
    const std::string folder = (dir / ("s" + which.substr(0, 1))).string();
    return test::RunCli("batch " + file + " --jobs 1 --shard " + which + " --out " + folder + extra);
  };
  // two throws of equal work on two jobs: each is one job's share, so its starts are split
  ASSERT_EQ(test::RunCli("batch " + file + " --jobs 2 --out " + (dir / "single").string()).exit_code, 0);
  const test::CliResult first = shard("1/2", "");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("start 0 of 3 solved"), std::string::npos) << first.output;
  EXPECT_FALSE(fs::exists(dir / "s1" / "throw" / "c" / "metrics.json"));  // a share: only starts
  EXPECT_TRUE(fs::exists(dir / "s1" / "throw" / "c" / "starts" / "start_0.json"));
  EXPECT_FALSE(fs::exists(dir / "s1" / "throw" / "c" / "starts" / "start_1.json"));

  const std::string merge = "merge " + file + " --shards " + (dir / "s1").string() + " " + (dir / "s2").string() +
                            " --out " + (dir / "merged").string();
  fs::create_directories(dir / "s2");  // shard 2 never ran
  const test::CliResult missing = test::RunCli(merge);
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("start 1: shard 2/2 is missing"), std::string::npos) << missing.output;

  const test::CliResult second = shard("2/2", " --resume");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  const test::CliResult merged = test::RunCli(merge);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  ExpectSameFiles(dir / "single", dir / "merged");
  EXPECT_TRUE(fs::exists(dir / "merged" / "throw" / "u" / "timeseries.png"));  // merge drew the finished run
}

// A resumed whole-run worker takes the starts already solved (a killed batch keeps them) and
// solves none again; without --reuse-starts it solves them all.
TEST(Batch, AResumedWorkerTakesTheStartsAlreadySolved) {
  const fs::path dir = test::TempDir("batch_reuse_starts");
  test::WriteText(dir / "throw.yaml", DoublePendulumThrow(R"(stiffness: {law: scaled_inertia, lambda: 10, mode: fixed}
optimal_control: {T: 0.4, N: 20, theta_dot_max: 2, multistart: 2, guess: random, seed: 3}
)"));
  const std::string worker = "worker " + (dir / "throw.yaml").string() + " --variant default --no-figures --out " +
                             (dir / "run").string();
  const test::CliResult first = test::RunCli(worker);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string metrics = test::ReadText(dir / "run" / "metrics.json");
  fs::remove(dir / "run" / "metrics.json");  // as a run killed after its starts
  const test::CliResult resumed = test::RunCli(worker + " --reuse-starts");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("Ipopt 0.000 s in this process"), std::string::npos) << resumed.output;
  EXPECT_EQ(test::ReadText(dir / "run" / "metrics.json"), metrics);
  const test::CliResult again = test::RunCli(worker);
  EXPECT_EQ(again.output.find("Ipopt 0.000 s in this process"), std::string::npos) << again.output;
}

TEST(Batch, ResumeSkipsCompleteRunsAndRerunsChangedOnes) {
  const fs::path dir = test::TempDir("batch_resume");
  test::WriteText(dir / "many.yaml", ManyVariants(3, 1, false));
  const std::string args = "batch " + (dir / "many.yaml").string() + " --out " + (dir / "out").string();
  ASSERT_EQ(test::RunCli(args).exit_code, 0);
  const std::string before = test::ReadText(dir / "out" / "many" / "k1" / "timeseries.csv");
  test::CliResult again = test::RunCli(args + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const std::string summary = test::ReadText(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"skipped\""), std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"status\": \"passed\""), std::string::npos) << summary;
  // change one variant: only it runs again
  std::string yaml = test::ReadText(dir / "many.yaml");
  yaml.replace(yaml.find("k: 15"), 5, "k: 16");
  test::WriteText(dir / "many.yaml", yaml);
  again = test::RunCli(args + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const std::string changed = test::ReadText(dir / "out" / "summary.json");
  EXPECT_NE(changed.find("\"variant\": \"k1\",\n      \"status\": \"passed\""), std::string::npos) << changed;
  EXPECT_NE(test::ReadText(dir / "out" / "many" / "k1" / "timeseries.csv"), before);
}

// --resume reads an earlier run's metrics.json as untrusted: a FIFO put in its place does not
// block the batch, and a marker of another shape (keys of the wrong type) means "run again".
TEST(Batch, ResumeRerunsARunWhoseMarkerIsAFifoOrMalformed) {
  const fs::path dir = test::TempDir("batch_resume_hostile");
  test::WriteText(dir / "many.yaml", ManyVariants(2, 1, false));
  const std::string args = "batch " + (dir / "many.yaml").string() + " --jobs 1 --out " + (dir / "out").string();
  ASSERT_EQ(test::RunCli(args).exit_code, 0);
  const fs::path k0 = dir / "out" / "many" / "k0" / "metrics.json";
  const fs::path k1 = dir / "out" / "many" / "k1" / "metrics.json";
  fs::remove(k0);
  ASSERT_EQ(mkfifo(k0.c_str(), 0600), 0);
  test::WriteText(k1, "{\"status\": 5, \"timeseries\": [], \"metrics\": 3, \"provenance\": \"x\"}\n");
  const test::CliResult again = test::RunCli(args + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const std::string summary = test::ReadText(dir / "out" / "summary.json");
  EXPECT_EQ(summary.find("\"skipped\""), std::string::npos) << summary;  // both ran again
  EXPECT_TRUE(fs::is_regular_file(k0));
  EXPECT_NE(test::ReadText(k1).find("\"status\": \"ok\""), std::string::npos);
}

// --resume keys a run on its inputs too: the model file, the files it includes, the tool's
// version. The model is a copy in a temporary folder, split into a main file and an include.
TEST(Batch, ResumeRerunsARunWhoseModelFilesChanged) {
  const fs::path dir = test::TempDir("batch_resume_model");
  fs::create_directories(dir / "model");
  const std::string pendulum = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
  test::WriteText(dir / "model" / "pendulum_body.xml", pendulum);
  test::WriteText(dir / "model" / "pendulum.xml", "<mujoco model=\"p\">\n  <include file=\"pendulum_body.xml\"/>\n</mujoco>\n");
  test::WriteText(dir / "p.yaml", "model: model/pendulum.xml\nduration: 1\ninitial: {qd: [1, -1]}\n"
                                  "stiffness: {law: diagonal, k: 20}\n");
  const std::string args = "batch " + (dir / "p.yaml").string() + " --out " + (dir / "out").string();
  const fs::path run = dir / "out" / "p" / "default";
  auto status = [&] {
    const std::string summary = test::ReadText(dir / "out" / "summary.json");
    const size_t at = summary.find("\"status\": \"");
    return at == std::string::npos ? summary : summary.substr(at + 11, summary.find('"', at + 11) - at - 11);
  };
  ASSERT_EQ(test::RunCli(args).exit_code, 0);
  EXPECT_EQ(status(), "passed");
  const std::string before = test::ReadText(run / "timeseries.csv");
  EXPECT_NE(test::ReadText(run / "metrics.json").find("\"inputs_hash\": \""), std::string::npos);

  // unchanged inputs: skipped
  ASSERT_EQ(test::RunCli(args + " --resume").exit_code, 0);
  EXPECT_EQ(status(), "skipped");

  // the main file edited (a comment: the run is the same, but its inputs are not): runs again
  test::WriteText(dir / "model" / "pendulum.xml", test::ReadText(dir / "model" / "pendulum.xml") + "<!-- edited -->\n");
  ASSERT_EQ(test::RunCli(args + " --resume").exit_code, 0);
  EXPECT_EQ(status(), "passed");
  EXPECT_EQ(test::ReadText(run / "timeseries.csv"), before);
  ASSERT_EQ(test::RunCli(args + " --resume").exit_code, 0);
  EXPECT_EQ(status(), "skipped");

  // the included file edited (link 1 heavier): runs again, with another motion
  std::string body = pendulum;
  body.replace(body.find("mass=\"5\""), 8, "mass=\"6\"");
  test::WriteText(dir / "model" / "pendulum_body.xml", body);
  ASSERT_EQ(test::RunCli(args + " --resume").exit_code, 0);
  EXPECT_EQ(status(), "passed");
  EXPECT_NE(test::ReadText(run / "timeseries.csv"), before);

  // outputs without inputs_hash (made by an older xstiff) are not reused
  std::string metrics = test::ReadText(run / "metrics.json");
  metrics.replace(metrics.find("\"inputs_hash\""), 13, "\"inputs_hash_of_another_tool\"");
  test::WriteText(run / "metrics.json", metrics);
  ASSERT_EQ(test::RunCli(args + " --resume").exit_code, 0);
  EXPECT_EQ(status(), "passed");
}

TEST(Batch, ADivergingRunFailsAloneAndKeepsItsDataUnderAClearName) {
  const fs::path dir = test::TempDir("batch_diverge");
  test::WriteText(dir / "d.yaml", ManyVariants(2, 1, true));
  const test::CliResult r = test::RunCli("batch " + (dir / "d.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string summary = test::ReadText(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"diverged\""), std::string::npos);
  EXPECT_NE(summary.find("\"status\": \"passed\""), std::string::npos);  // the others ran
  EXPECT_TRUE(fs::exists(dir / "out" / "d" / "blows_up" / "timeseries.diverged.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "d" / "blows_up" / "timeseries.csv"));
}

// SIGTERM mid-batch: prompt exit with 143 (128 + SIGTERM), no temporary or half-written file left behind.
TEST(Batch, SigtermStopsPromptlyAndLeavesNoHalfWrittenFiles) {
  const fs::path dir = test::TempDir("batch_signal");
  test::WriteText(dir / "long.yaml", ManyVariants(80, 5, false));  // ~80 × 0.1 s at one job
  const std::string command = std::string(XSTIFF_CLI) + " batch " + (dir / "long.yaml").string() + " --jobs 1 --out " +
                              (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait until some runs are done, then signal
  for (int i = 0; i < 200 && !fs::exists(dir / "out" / "long" / "k2" / "metrics.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << test::ReadText(dir / "log.txt");
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << test::ReadText(dir / "log.txt");
  EXPECT_NE(test::ReadText(dir / "out" / "summary.json").find("\"interrupted\": true"), std::string::npos);
  int complete = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "out")) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
    if (e.path().filename() == "metrics.json") {
      ++complete;
      EXPECT_TRUE(fs::exists(e.path().parent_path() / "timeseries.csv")) << e.path();
    }
  }
  EXPECT_LT(complete, 80);  // it stopped early
}

}  // namespace
}  // namespace xstiff
