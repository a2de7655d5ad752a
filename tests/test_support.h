// Shared helpers for the tests: repository paths, temporary folders, running the CLI.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/mujoco_handlers.h"

namespace xstiff::test {

// every test binary routes MuJoCo errors and warnings through xstiff (no MUJOCO_LOG.TXT)
inline const bool kMujocoHandlersInstalled = (InstallMujocoHandlers(), true);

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

// Runs the built xstiff binary with the given arguments (shell-quoted by the caller).
inline CliResult RunCli(const std::string& args) {
  const std::string command = std::string(XSTIFF_CLI) + " " + args + " 2>&1";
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

}  // namespace xstiff::test
