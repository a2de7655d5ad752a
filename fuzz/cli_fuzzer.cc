// libFuzzer entry for the command line: the bytes are split into argv (at NUL bytes if there
// are any, else at whitespace) and run in-process through RunCommandLine, the CLI's parsing
// and dispatch, in a fresh copy of a fixture folder (fuzz/cli_fixtures.h) that is the working
// folder for that one input. Findings, besides crashes, sanitizer reports and timeouts:
//   an uncaught exception (RunCommandLine catches InputError and std::exception),
//   an exit code other than 0, 1 or 2 (128 + N only comes from a signal, and none is sent),
//   a file written, changed or removed outside the output folders the command line names,
//   a temporary file left behind (TMPDIR points into the fuzzer's own folder).
// Inputs that could write outside the run folder or take long are skipped, not run: a path
// that is absolute or has "..", the `bench` verb (timing loops), --jobs above 2. The process
// is pinned to one CPU, so worker threads share one core. See docs/fuzzing.md.
#include <sched.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../app/commands.h"
#include "cli_fixtures.h"
#include "common/mujoco_handlers.h"

namespace {

namespace fs = std::filesystem;

struct Folders {
  fs::path base;      // the fuzzer's own temporary folder: fixtures/, run/, tmp/ and nothing else
  fs::path fixtures;  // made once
  fs::path run;       // a copy of fixtures/ per input, the input's working folder
  fs::path tmp;       // TMPDIR of the commands: must be empty after each input
};
Folders g;
std::map<std::string, std::string> g_fixture_bytes;  // relative path -> content, regular files

void WriteFile(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

[[noreturn]] void Finding(const std::string& what) {
  std::fprintf(stderr, "==cli_fuzzer== FINDING: %s\n", what.c_str());
  std::abort();
}

// The arguments: at NUL bytes if any, else at runs of whitespace.
std::vector<std::string> SplitArgs(const std::string& bytes) {
  std::vector<std::string> args;
  if (bytes.find('\0') != std::string::npos) {
    std::string arg;
    for (char c : bytes) {
      if (c == '\0') {
        args.push_back(arg);
        arg.clear();
      } else {
        arg += c;
      }
    }
    args.push_back(arg);
  } else {
    std::istringstream words(bytes);
    for (std::string w; words >> w;) args.push_back(w);
  }
  return args;
}

// The value of an option at args[i]: "--out=X" or the next argument.
std::string OptionValue(const std::vector<std::string>& args, size_t i, const std::string& option) {
  const std::string& a = args[i];
  if (a.compare(0, option.size() + 1, option + "=") == 0) return a.substr(option.size() + 1);
  return i + 1 < args.size() ? args[i + 1] : "";
}

bool StartsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// Whether the fuzzer runs this command line at all (see the file comment).
bool Runnable(const std::vector<std::string>& args) {
  if (args.size() > 32) return false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "bench") return false;
    if (a.find("..") != std::string::npos) return false;
    if (StartsWith(a, "/") || a.find("=/") != std::string::npos) return false;
    if (StartsWith(a, "--jobs")) {
      const std::string v = OptionValue(args, i, "--jobs");
      const bool small = v == "0" || v == "1" || v == "2";
      const bool has_digit = v.find_first_of("0123456789") != std::string::npos;
      if (has_digit && !small && !StartsWith(v, "-")) return false;
    }
  }
  return true;
}

// The folders (relative to the run folder) the command line may write into: every --out
// value, `run`'s default renders/, and for `report` and `adapt` every positional argument
// (report DIR, adapt IN OUT). Generous on purpose: a file outside all of them is a finding.
std::vector<fs::path> AllowedRoots(const std::vector<std::string>& args) {
  std::vector<fs::path> roots;
  bool has_out = false;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" || StartsWith(args[i], "--out=")) {
      roots.push_back(OptionValue(args, i, "--out"));
      has_out = true;
    }
  }
  const std::string verb = args.empty() ? "" : args[0];
  if (verb == "run" && !has_out) roots.push_back("renders");
  if (verb == "report" || verb == "adapt") {
    for (size_t i = 1; i < args.size(); ++i) {
      if (!StartsWith(args[i], "-")) roots.push_back(args[i]);
    }
  }
  for (fs::path& r : roots) r = r.lexically_normal();
  return roots;
}

bool Under(const fs::path& relative, const std::vector<fs::path>& roots) {
  for (fs::path root : roots) {
    if (!root.has_filename()) root = root.parent_path();  // "out/" -> "out"
    if (root.empty() || root == ".") return true;
    auto r = root.begin(), p = relative.begin();
    while (r != root.end() && p != relative.end() && *r == *p) ++r, ++p;
    if (r == root.end()) return true;
  }
  return false;
}

// A folder on the way to an output folder (`--out a/b` makes a/ too).
bool AncestorOfRoot(const fs::path& relative, const std::vector<fs::path>& roots) {
  for (const fs::path& root : roots) {
    auto r = root.begin(), p = relative.begin();
    while (r != root.end() && p != relative.end() && *r == *p) ++r, ++p;
    if (p == relative.end()) return true;
  }
  return false;
}

void CopyFixtures() {
  std::error_code ec;
  fs::remove_all(g.run, ec);
  fs::copy(g.fixtures, g.run, fs::copy_options::recursive, ec);
  if (ec) Finding("cannot copy the fixtures: " + ec.message());
  ::mkfifo((g.run / "fifo").c_str(), 0600);  // fs::copy skips FIFOs
}

// Everything in the run folder that is new, changed or gone, outside the allowed roots.
void CheckWrites(const std::vector<std::string>& args) {
  const std::vector<fs::path> roots = AllowedRoots(args);
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(g.run, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path relative = it->path().lexically_relative(g.run);
    if (relative == "fifo" || Under(relative, roots)) continue;
    if (it->is_directory(ec) && !it->is_symlink(ec) && AncestorOfRoot(relative, roots)) continue;
    const std::string key = relative.string();
    const bool fixture_dir = fs::is_directory(g.fixtures / relative, ec) && it->is_directory(ec) && !it->is_symlink(ec);
    if (fixture_dir) continue;
    auto f = g_fixture_bytes.find(key);
    if (f == g_fixture_bytes.end()) Finding("wrote " + key + " outside the output folders of the command line");
    if (it->is_symlink(ec) || !it->is_regular_file(ec) || ReadFile(it->path()) != f->second) {
      Finding("changed the fixture " + key + " outside the output folders of the command line");
    }
  }
  for (const auto& [key, bytes] : g_fixture_bytes) {
    if (!Under(fs::path(key), roots) && !fs::exists(g.run / key, ec)) Finding("removed the fixture " + key);
  }
  for (auto it = fs::directory_iterator(g.tmp, ec); it != fs::directory_iterator(); it.increment(ec)) {
    Finding("left a temporary file behind: " + it->path().string());
  }
  for (auto it = fs::directory_iterator(g.base, ec); it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name != "fixtures" && name != "run" && name != "tmp") Finding("wrote " + it->path().string());
  }
}

int Run(const std::vector<std::string>& args) {
  std::vector<std::string> storage = {"xstiff"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (::chdir(g.run.c_str()) != 0) Finding("cannot enter the run folder");
  // stdout (tables, --help) to /dev/null: it is what the command prints, not a finding;
  // stderr stays, for the sanitizers' and the CLI's messages
  std::cout.flush();
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  std::FILE* null = std::fopen("/dev/null", "w");
  ::dup2(::fileno(null), STDOUT_FILENO);
  const int code = xstiff::cli::RunCommandLine(static_cast<int>(storage.size()), argv.data());
  std::cout.flush();
  std::fflush(stdout);
  ::dup2(saved, STDOUT_FILENO);
  ::close(saved);
  std::fclose(null);
  if (::chdir(g.base.c_str()) != 0) Finding("cannot leave the run folder");
  return code;
}

void MakeFixtures() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/xstiff_cli_fuzz_XXXXXX";
  if (!::mkdtemp(pattern.data())) Finding("mkdtemp failed");
  g.base = pattern;
  g.fixtures = g.base / "fixtures";
  g.run = g.base / "run";
  g.tmp = g.base / "tmp";
  fs::create_directories(g.fixtures / "scenarios");
  fs::create_directories(g.tmp);
  ::setenv("TMPDIR", g.tmp.c_str(), 1);  // the CLI's temporary files (workers, atomic writes)
  fs::copy_file(fs::path(XSTIFF_SOURCE_DIR) / "models/double_pendulum.xml", g.fixtures / "m.xml");
  WriteFile(g.fixtures / "s.yaml", xstiff::fuzz::kOneRunScenario);
  WriteFile(g.fixtures / "scenarios/two.yaml", xstiff::fuzz::kTwoRunScenario);
  WriteFile(g.fixtures / "bad.yaml", xstiff::fuzz::kBadScenario);
  // out/: a batch's outputs, for report, merge and --resume
  const fs::path run = g.run;
  g.run = g.fixtures;
  const int code = Run({"batch", "scenarios", "--out", "out", "--jobs", "1"});
  g.run = run;
  if (code != 0) Finding("the fixture batch failed with exit code " + std::to_string(code));
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(g.fixtures)) {
    if (e.is_regular_file()) g_fixture_bytes[e.path().lexically_relative(g.fixtures).string()] = ReadFile(e.path());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // as main() does (app/main.cc)
  xstiff::InstallMujocoHandlers();
  std::signal(SIGXFSZ, SIG_IGN);
  // one core: worker threads of --jobs 2 and the render pool share it
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(sched_getcpu() >= 0 ? sched_getcpu() : 0, &one);
  sched_setaffinity(0, sizeof one, &one);
  MakeFixtures();
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(g.base, ec);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> args = SplitArgs(std::string(reinterpret_cast<const char*>(data), size));
  if (!Runnable(args)) return 0;
  CopyFixtures();
  const int code = Run(args);
  if (code != 0 && code != 1 && code != 2) Finding("exit code " + std::to_string(code));
  CheckWrites(args);
  return 0;
}
