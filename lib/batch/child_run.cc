#include "batch/child_run.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "batch/batch_runner.h"
#include "batch/temp_dir.h"
#include "common/cancellation.h"
#include "common/errors.h"
#include "output/part_files.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// The last lines of the child's output, for the run's error detail.
std::string Tail(const std::string& path, size_t max_chars) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text.size() > max_chars ? "…" + text.substr(text.size() - max_chars) : text;
}

}  // namespace

std::string SelfExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : self.string();
}

namespace {

// Runs `args` (args[0] the executable) with its output in `log`, waits for it, and throws
// RunError naming `who` when it was killed or exited non-zero.
void RunWorkerProcess(std::vector<std::string> args, const std::string& log, const std::string& who) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (log_fd < 0) throw RunError(log + ": cannot create the worker log: " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log_fd);
    throw RunError("cannot start a worker process: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    // child: only async-signal-safe calls until exec (the parent has other threads)
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed batch takes its workers with it
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(log_fd);
  // A signal to the batch alone (SIGTERM from a scheduler) reaches the worker too, so it stops
  // as a run in a worker thread would; Ctrl-C on a terminal reaches both anyway.
  int status = 0;
  bool forwarded = false;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw RunError("waiting for the worker process: " + std::string(std::strerror(errno)));
    if (Interrupted() && !forwarded) {
      ::kill(pid, InterruptSignal());
      forwarded = true;
    }
    ::usleep(10000);  // 10 ms: a run takes seconds, a signal is answered within a step
  }

  if (WIFSIGNALED(status)) {
    throw RunError(who + " was killed by signal " + std::to_string(WTERMSIG(status)) + ": " + Tail(log, 400));
  }
  if (WEXITSTATUS(status) != 0) {
    throw RunError(who + " exited with code " + std::to_string(WEXITSTATUS(status)) + ": " + Tail(log, 400));
  }
}

}  // namespace

void SolvePartsInChildProcess(const std::string& executable, const Scenario& s, const std::string& variant_dir,
                              const std::vector<int>& starts) {
  const TempDir scratch("xstiff_worker_");
  std::vector<std::string> args = {executable, "worker", s.source_file, "--variant", s.variant, "--out", variant_dir,
                                   "--start"};
  std::string named;
  for (int start : starts) {
    args.push_back(std::to_string(start));
    named += (named.empty() ? "" : ",") + std::to_string(start);
  }
  const std::string who = "worker process for " + s.name + "/" + s.variant + " " + KindOf(s).parts.name + " " + named;
  RunWorkerProcess(args, (scratch.path() / "worker.log").string(), who);
  for (int start : starts) {
    if (!ReadPartFile(VariantFolder(variant_dir), s, start)) {
      throw RunError(who + " left no valid " + PartFile(VariantFolder(variant_dir), s, start));
    }
  }
}

VariantOutcome RunInChildProcess(const std::string& executable, const Scenario& s, const std::string& variant_dir,
                                 bool figures, const RenderRequest& request, bool reuse_starts) {
  const TempDir scratch("xstiff_worker_");
  const std::string out = variant_dir.empty() ? (scratch.path() / "run").string() : variant_dir;
  std::vector<std::string> args = {executable, "worker", s.source_file, "--variant", s.variant, "--out", out};
  if (!figures) args.push_back("--no-figures");
  if (request.frames) args.push_back("--render");
  if (request.video) args.push_back("--video");
  if (reuse_starts) args.push_back("--reuse-starts");
  const std::string who = "worker process for " + s.name + "/" + s.variant;
  RunWorkerProcess(args, (scratch.path() / "worker.log").string(), who);
  std::optional<VariantOutcome> o = LoadRecordedOutcome(VariantFolder(out), s);
  if (!o) throw RunError(who + " left no complete outputs of this scenario in " + out);
  return std::move(*o);
}

}  // namespace xstiff
