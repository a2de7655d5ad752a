// Shared helpers for the tests: repository paths, temporary folders, running the CLI.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "mujoco_warnings.h"

namespace xstiff::test {

// MuJoCo's errors and warnings go through xstiff's handlers in every test binary (no
// MUJOCO_LOG.TXT), and a warning fails the test: test_main.cc, mujoco_warnings.h.

inline std::string SourcePath(const std::string& relative) { return std::string(XSTIFF_SOURCE_DIR) + "/" + relative; }

// A fresh, empty folder under the system temp dir, unique per test process and name.
inline std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("xstiff_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line and collects its stdout and stderr.
inline CliResult RunShell(const std::string& command) {
  CliResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Runs the built xstiff binary with the given arguments (shell-quoted by the caller).
inline CliResult RunCli(const std::string& args) { return RunShell(std::string(XSTIFF_CLI) + " " + args + " 2>&1"); }

// RunCli under `timeout`: a run that blocks (on a FIFO, a device, a loop that never ends) is
// killed after `seconds` (SIGTERM, then SIGKILL 5 s later) and reported as exit code 124 or
// 137, so a regression fails the test instead of hanging it. The limit is a guard, not a
// measurement: generous, never the thing a test asserts on.
inline CliResult RunCliBounded(const std::string& args, int seconds = 60) {
  return RunShell("timeout -k 5 " + std::to_string(seconds) + " " + std::string(XSTIFF_CLI) + " " + args +
                  " 2>&1 </dev/null");
}

// A FIFO for tests of code that must refuse one without opening it for reading. Should the
// code under test block in open() or read() on it (a regression), a writer opens and closes
// the FIFO after `seconds`, again every 100 ms, so the reader sees end of file and the test
// fails instead of hanging.
class GuardedFifo {
 public:
  explicit GuardedFifo(const std::filesystem::path& path, int seconds = 20) : path_(path) {
    ok_ = ::mkfifo(path.c_str(), 0600) == 0;
    guard_ = std::thread([this, seconds] {
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
      while (!stop_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (std::chrono::steady_clock::now() < until) continue;
        // O_NONBLOCK: fails at once (ENXIO) while nobody reads, so the guard never blocks
        const int fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd >= 0) ::close(fd);
      }
    });
  }
  ~GuardedFifo() {
    stop_ = true;
    guard_.join();
  }
  bool ok() const { return ok_; }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
  bool ok_ = false;
  std::atomic<bool> stop_{false};
  std::thread guard_;
};

// Runs `body` in a forked child killed after `seconds` (SIGALRM; a figure takes about 1 s), for code that would loop
// forever if a fix regressed. Returns the body's result (0-125), 126 if it threw, or
// 128 + the signal that ended the child (142 for the alarm). Call only from a test with no
// other threads running (ctest runs each test in its own process).
inline int RunInChild(const std::function<int()>& body, int seconds = 30) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::alarm(seconds);
    int code = 126;
    try {
      code = body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child threw: %s\n", e.what());
    }
    std::fflush(nullptr);
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace xstiff::test
