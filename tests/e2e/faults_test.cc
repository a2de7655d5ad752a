// Faults during a run (issue 7), end to end through the xstiff binary: a read-only or full
// output folder, a file-size limit, SIGINT/SIGTERM mid-run, an energy blow-up inside a batch,
// a failed Ipopt solve. Each asserts the exit code, the message, and that no file under a final
// name is partial and no temporary file is left.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <cstring>
#include <iostream>
#include <regex>
#include <thread>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A free-oscillation scenario of the double pendulum; `extra` adds or overrides top-level keys.
std::string Pendulum(double duration, const std::string& extra = "") {
  return "model: " + test::SourcePath("models/double_pendulum.xml") + "\nduration: " + std::to_string(duration) +
         "\ninitial: {qd: [1, -1]}\nstiffness: {law: diagonal, k: 50}\n" + extra;
}

struct Child {
  pid_t pid = -1;
  int out = -1;  // read end of the child's stdout + stderr
};

// Starts the xstiff binary with `args`, stdout and stderr into a pipe (a pipe is not subject to
// RLIMIT_FSIZE, a log file would be). fsize_limit > 0 sets RLIMIT_FSIZE in the child; SIGXFSZ
// keeps its default action there: xstiff itself must ignore it (app/main.cc).
Child Spawn(const std::vector<std::string>& args, rlim_t fsize_limit = 0) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    if (fsize_limit > 0) {
      const rlimit limit{fsize_limit, fsize_limit};
      setrlimit(RLIMIT_FSIZE, &limit);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(XSTIFF_CLI));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(XSTIFF_CLI, argv.data());
    _exit(127);
  }
  close(fds[1]);
  return {pid, fds[0]};
}

struct Finished {
  int status = 0;
  std::string output;
  bool exited() const { return WIFEXITED(status); }
  int code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
};

// Reads the child's output to its end, then reaps it.
Finished Wait(const Child& c) {
  Finished f;
  char buffer[4096];
  ssize_t n;
  while ((n = read(c.out, buffer, sizeof buffer)) > 0) f.output.append(buffer, n);
  close(c.out);
  waitpid(c.pid, &f.status, 0);
  return f;
}

Finished RunLimited(const std::vector<std::string>& args, rlim_t fsize_limit = 0) {
  return Wait(Spawn(args, fsize_limit));
}

std::vector<fs::path> TemporaryFiles(const fs::path& root) {
  std::vector<fs::path> found;
  if (!fs::exists(root)) return found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path());
  }
  return found;
}

size_t CountFiles(const fs::path& root) {
  size_t n = 0;
  if (!fs::exists(root)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) n += e.is_regular_file();
  return n;
}

// The line of `text` that starts with `from` (for the [measured] notes), or "".
std::string ErrorLine(const std::string& text, const std::string& from = "error: ") {
  const size_t at = text.find(from);
  return at == std::string::npos ? "" : text.substr(at, text.find('\n', at) - at);
}

std::string Escape(const std::string& s) { return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)"); }

// A tmpfs mounted for one test, unmounted by the destructor (so also when an ASSERT fails).
// Needs root (CAP_SYS_ADMIN); ok() is false otherwise.
class TmpfsMount {
 public:
  TmpfsMount(const fs::path& dir, const std::string& options) : dir_(dir) {
    mounted_ = geteuid() == 0 && mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
    if (!mounted_) why_ = geteuid() != 0 ? "not root" : std::string("mount failed: ") + std::strerror(errno);
  }
  ~TmpfsMount() {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
  }
  bool ok() const { return mounted_; }
  const std::string& why() const { return why_; }
  bool RemountReadOnly(const std::string& options) {
    return mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, options.c_str()) == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

bool CanCreateFileIn(const fs::path& dir) {
  const fs::path probe = dir / ".probe";
  FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) return false;
  std::fclose(f);
  fs::remove(probe);
  return true;
}

// A second run into a folder that turned read-only: exit 1, the path and the system's reason,
// and the first run's files untouched.
TEST(Faults, ReadOnlyOutputFolderNamesThePathAndKeepsEarlierFilesWhole) {
  const fs::path dir = test::TempDir("faults_ro");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  test::WriteText(dir / "s.yaml", Pendulum(0.1));
  TmpfsMount tmpfs(out, "size=16m");  // as root (CI): chmod is ignored for root, a ro mount is not
  ASSERT_EQ(RunLimited({"run", (dir / "s.yaml").string(), "--out", out.string()}).code(), 0);
  const fs::path variant = out / "s" / "default";
  const std::string csv = test::ReadText(variant / "timeseries.csv");
  const std::string metrics = test::ReadText(variant / "metrics.json");
  ASSERT_FALSE(csv.empty());
  std::string how;
  if (tmpfs.ok()) {
    ASSERT_TRUE(tmpfs.RemountReadOnly("size=16m")) << std::strerror(errno);
    how = "read-only tmpfs";
  } else {
    fs::permissions(variant, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                 fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    how = "chmod 555 (" + tmpfs.why() + ")";
  }
  if (CanCreateFileIn(variant)) GTEST_SKIP() << "could not make " << variant << " read-only by " << how;

  test::WriteText(dir / "s.yaml", Pendulum(0.2));  // a changed scenario: new outputs to write
  const Finished r = RunLimited({"run", (dir / "s.yaml").string(), "--out", out.string()});
  std::error_code ignored;  // undo the chmod so TempDir can clean up (fails harmlessly on the ro mount)
  fs::permissions(variant, fs::perms::owner_all, fs::perm_options::add, ignored);
  EXPECT_EQ(r.code(), 1) << how << "\n" << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("cannot write " + Escape((variant / "timeseries.csv").string()) +
                                                     ": (Read-only file system|Permission denied)")))
      << how << "\n" << r.output;
  EXPECT_EQ(test::ReadText(variant / "timeseries.csv"), csv);
  EXPECT_EQ(test::ReadText(variant / "metrics.json"), metrics);
  EXPECT_EQ(TemporaryFiles(out), std::vector<fs::path>{});
  std::cerr << "[measured] " << how << ": " << ErrorLine(r.output, "cannot write") << "\n";
}

// A full file system (a 64 KiB tmpfs, root only) holding an earlier run's files: the write
// fails with ENOSPC, the earlier complete time series stays, the earlier metrics.json is gone
// (it marks a complete run, and would vouch for a mix of old and new files).
TEST(Faults, FullDiskLeavesNoPartialOrTemporaryFile) {
  const fs::path dir = test::TempDir("faults_full");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  TmpfsMount tmpfs(out, "size=64k");
  if (!tmpfs.ok()) GTEST_SKIP() << "needs a tmpfs mount (" << tmpfs.why() << "); FileSizeLimit covers the same path";
  const fs::path variant = out / "s" / "default";
  fs::create_directories(variant);
  const std::string earlier = "time,q:joint1\n0,0\n";  // stands for an earlier run's complete file
  test::WriteText(variant / "timeseries.csv", earlier);
  test::WriteText(variant / "metrics.json", "{}\n");

  test::WriteText(dir / "s.yaml", Pendulum(2));  // ~400 kB of time series: does not fit
  const Finished r = RunLimited({"run", (dir / "s.yaml").string(), "--out", out.string()});
  EXPECT_EQ(r.code(), 1) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("cannot write " + Escape((variant / "timeseries.csv").string()) +
                                                     ": No space left on device")))
      << r.output;
  EXPECT_EQ(test::ReadText(variant / "timeseries.csv"), earlier);
  EXPECT_FALSE(fs::exists(variant / "metrics.json"));
  EXPECT_EQ(TemporaryFiles(out), std::vector<fs::path>{});
  std::cerr << "[measured] " << ErrorLine(r.output, "cannot write") << "\n";
}

// RLIMIT_FSIZE (ulimit -f): a real OS-level write fault without root. write() fails with
// EFBIG once the limit is reached; the process must not die of SIGXFSZ.
TEST(Faults, FileSizeLimitFailsTheWriteWithItsPathAndLeavesNothingPartial) {
  const fs::path dir = test::TempDir("faults_fsize");
  const fs::path out = dir / "out";
  test::WriteText(dir / "s.yaml", Pendulum(1));  // ~200 kB of time series
  const Finished r = RunLimited({"run", (dir / "s.yaml").string(), "--out", out.string()}, 16 << 10);
  ASSERT_TRUE(r.exited()) << "killed by signal " << WTERMSIG(r.status) << "\n" << r.output;
  EXPECT_EQ(r.code(), 1) << r.output;
  const fs::path variant = out / "s" / "default";
  EXPECT_TRUE(std::regex_search(r.output, std::regex("cannot write " + Escape((variant / "timeseries.csv").string()) +
                                                     ": File too large")))
      << r.output;
  EXPECT_FALSE(fs::exists(variant / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(variant / "metrics.json"));
  EXPECT_EQ(TemporaryFiles(out), std::vector<fs::path>{});
  std::cerr << "[measured] " << ErrorLine(r.output, "cannot write") << "\n";
}

class SignalDuringRun : public ::testing::TestWithParam<int> {};

// SIGINT/SIGTERM while `xstiff run` is stepping a long simulation (~2·10⁷ steps, about a minute
// undisturbed): it stops within a step, exits 128 + the signal (130 / 143, the shell's
// convention), and writes nothing.
TEST_P(SignalDuringRun, StopsPromptlyWithExitCode128PlusTheSignalAndWritesNothing) {
  const int signal = GetParam();
  const fs::path dir = test::TempDir("faults_signal_" + std::to_string(signal));
  const fs::path out = dir / "out";
  test::WriteText(dir / "long.yaml", Pendulum(20000, "record: {rate: 1}\n"));
  const Child c = Spawn({"run", (dir / "long.yaml").string(), "--out", out.string()});
  ASSERT_GT(c.pid, 0);
  // loading takes well under a second; the child must still be stepping when signalled
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  int status = 0;
  ASSERT_EQ(waitpid(c.pid, &status, WNOHANG), 0) << "the run ended before the signal";
  const auto sent = Clock::now();
  ASSERT_EQ(kill(c.pid, signal), 0);
  const Finished f = Wait(c);
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  std::cerr << "[measured] signal " << signal << " -> exit after " << seconds << " s\n";
  // the bound is about the response to the signal (the loop polls a flag every step), not
  // speed: 5 s allows a loaded 2-core machine; ignoring the signal would take about a minute
  EXPECT_LT(seconds, 5.0);
  ASSERT_TRUE(f.exited()) << "killed by signal " << WTERMSIG(f.status) << "\n" << f.output;
  EXPECT_EQ(f.code(), signal == SIGINT ? 130 : 143) << f.output;
  EXPECT_NE(f.output.find("interrupted by signal " + std::to_string(signal) + " at t = "), std::string::npos) << f.output;
  EXPECT_EQ(CountFiles(out), 0u) << "an interrupted run writes nothing";
  EXPECT_EQ(TemporaryFiles(out), std::vector<fs::path>{});
}

INSTANTIATE_TEST_SUITE_P(Faults, SignalDuringRun, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& p) { return p.param == SIGINT ? "SIGINT" : "SIGTERM"; });

// `worker` (one run of a batch in its own process) answers SIGTERM the same way: 143, nothing
// written, so the batch that started it can tell an interrupted run from a failed one.
TEST(Faults, SigtermStopsAWorkerProcessWithExitCode143) {
  const fs::path dir = test::TempDir("faults_signal_worker");
  const fs::path out = dir / "out";
  test::WriteText(dir / "long.yaml", Pendulum(20000, "record: {rate: 1}\n"));
  const Child c = Spawn({"worker", (dir / "long.yaml").string(), "--variant", "default", "--out", out.string()});
  ASSERT_GT(c.pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  int status = 0;
  ASSERT_EQ(waitpid(c.pid, &status, WNOHANG), 0) << "the run ended before the signal";
  ASSERT_EQ(kill(c.pid, SIGTERM), 0);
  const Finished f = Wait(c);
  ASSERT_TRUE(f.exited()) << "killed by signal " << WTERMSIG(f.status) << "\n" << f.output;
  EXPECT_EQ(f.code(), 143) << f.output;
  EXPECT_NE(f.output.find("interrupted by signal 15 at t = "), std::string::npos) << f.output;
  EXPECT_EQ(CountFiles(out), 0u);
}

// SIGINT while Ipopt iterates (the uncoupled shoulder throw: 8 starts, about 770 iterations,
// several seconds undisturbed; the Fig. 10 throw now ends within a second, before the signal):
// Ipopt's intermediate callback stops it; the run is not written as a failed solve.
TEST(Faults, SigintDuringAnIpoptSolveStopsPromptly) {
  const fs::path dir = test::TempDir("faults_signal_ocp");
  const fs::path out = dir / "out";
  const Child c = Spawn({"run", test::SourcePath("scenarios/fig12_13_shoulder_throw.yaml"), "--variant",
                         "uncoupled", "--out", out.string()});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  int status = 0;
  ASSERT_EQ(waitpid(c.pid, &status, WNOHANG), 0) << "the solve ended before the signal";
  const auto sent = Clock::now();
  ASSERT_EQ(kill(c.pid, SIGINT), 0);
  const Finished f = Wait(c);
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  std::cerr << "[measured] SIGINT during Ipopt -> exit after " << seconds << " s\n";
  EXPECT_LT(seconds, 5.0);  // one Ipopt iteration (~ms) plus the signal response; see above
  ASSERT_TRUE(f.exited()) << f.output;
  EXPECT_EQ(f.code(), 130) << f.output;  // 128 + SIGINT
  EXPECT_NE(f.output.find("interrupted by signal 2"), std::string::npos) << f.output;
  // the run is not written; only the starts solved before the signal are kept, whole, for
  // --resume (output/start_files.h)
  const fs::path starts = out / "fig12_13_shoulder_throw" / "uncoupled" / "starts";
  EXPECT_EQ(CountFiles(out), CountFiles(starts));
  if (fs::exists(starts)) {
    for (const auto& e : fs::directory_iterator(starts)) {
      EXPECT_EQ(e.path().filename().string().rfind("start_", 0), 0u) << e.path();
      EXPECT_EQ(test::ReadText(e.path()).back(), '\n') << e.path();  // complete (written atomically)
    }
  }
}

// An energy blow-up (RK4 at ωh ≈ 3.6, past its stability limit 2.83) is caught as such before
// any NaN, kept in timeseries.diverged.csv, and the batch's other runs still pass.
TEST(Faults, EnergyBlowUpInABatchIsADivergedRunAndTheOthersStillRun) {
  const fs::path dir = test::TempDir("faults_energy");
  test::WriteText(dir / "e.yaml", Pendulum(1, "variants:\n  fine: {}\n  blows_up:\n    timestep: 0.01\n"
                                              "    record: {rate: 100}\n    stiffness: {law: diagonal, k: 5000}\n"));
  const Finished r = RunLimited({"batch", (dir / "e.yaml").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.code(), 1) << r.output;
  const std::string summary = test::ReadText(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"passed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"diverged\""), std::string::npos) << summary;
  const fs::path blown = dir / "out" / "e" / "blows_up";
  const std::string metrics = test::ReadText(blown / "metrics.json");
  EXPECT_NE(metrics.find("\"reason\": \"energy blow-up: E_total rose "), std::string::npos) << metrics;
  const std::string csv = test::ReadText(blown / "timeseries.diverged.csv");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 2);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  EXPECT_FALSE(fs::exists(blown / "timeseries.csv"));
  std::cerr << "[measured] " << ErrorLine(metrics, "\"reason\"") << "\n";
}

// A solve stopped by max_iter is a failed run: exit 1, status not ok, Ipopt's status name and
// the kept point's objective and constraint violation in metrics.json, its replay kept.
TEST(Faults, FailedIpoptSolveIsReportedWithItsStatusAndTheKeptPoint) {
  const fs::path dir = test::TempDir("faults_ipopt");
  test::WriteText(dir / "t.yaml", "model: " + test::SourcePath("models/double_pendulum.xml") +
                                      "\ninitial: {q: [0, 0]}\nstiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\n"
                                      "optimal_control: {T: 0.5, N: 30, seed: 3, max_iter: 2}\n");
  const Finished r = RunLimited({"run", (dir / "t.yaml").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.code(), 1) << r.output;
  const fs::path variant = dir / "out" / "t" / "default";
  const std::string metrics = test::ReadText(variant / "metrics.json");
  EXPECT_NE(metrics.find("\"status\": \"solver_failed\""), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"passed\": false"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"reason\": \"Ipopt: Maximum_Iterations_Exceeded (best of 1 start(s): 2 iterations, "
                         "objective "),
            std::string::npos)
      << metrics;
  for (const char* key : {"\"ipopt_status\": -1", "\"ipopt_iterations\": 2", "\"objective\":", "\"constraint_violation\":"}) {
    EXPECT_NE(metrics.find(key), std::string::npos) << key;
  }
  EXPECT_TRUE(fs::exists(variant / "timeseries.diverged.csv"));
  EXPECT_NE(r.output.find("Maximum_Iterations_Exceeded"), std::string::npos) << r.output;
  std::cerr << "[measured] " << ErrorLine(metrics, "\"reason\"") << "\n";
}

}  // namespace
}  // namespace xstiff
