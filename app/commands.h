// The xstiff CLI's verbs. Each registers its subcommand and options; main() dispatches.
// Exit codes: 0 success, 1 a run failed (diverged, expectation failed, write error),
// 2 bad input (usage, scenario, model).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace xstiff::cli {

using Command = std::function<int()>;

Command AddRun(CLI::App& app);
Command AddCheck(CLI::App& app);
Command AddModes(CLI::App& app);
Command AddBench(CLI::App& app);

}  // namespace xstiff::cli

#include <optional>
#include <string>
#include <vector>

namespace xstiff::cli {

struct RunSummary {
  int variants = 0;
  int failed = 0;    // diverged or an expectation failed
  int diverged = 0;
};

// Loads every file first (a bad file fails before anything is written), runs every variant,
// writes outputs under out_dir if given, prints the comparison.
RunSummary RunScenarioFiles(const std::vector<std::string>& files, const std::optional<std::string>& out_dir,
                      const std::string& only_variant);

}  // namespace xstiff::cli
