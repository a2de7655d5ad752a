// The xstiff CLI's verbs. Each registers its subcommand and options; RunCommandLine dispatches.
// Exit codes: 0 success, 1 a run failed (diverged, expectation failed, write error), 2 bad input
// (usage, scenario, model), 128 + N stopped by signal N (130 SIGINT, 143 SIGTERM).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "batch/run_list.h"
#include "scenario/scenario.h"

namespace xstiff::cli {

using Command = std::function<int()>;

// Parses argv and runs the verb it names; returns the exit code above (app/command_line.cc).
// main() installs the process-wide handlers first (MuJoCo's, SIGXFSZ ignored).
int RunCommandLine(int argc, char** argv);

Command AddRun(CLI::App& app);
Command AddCheck(CLI::App& app);
Command AddBatch(CLI::App& app);
Command AddMerge(CLI::App& app);
Command AddReport(CLI::App& app);
Command AddModes(CLI::App& app);
Command AddBench(CLI::App& app);
Command AddWorker(CLI::App& app);
Command AddAdapt(CLI::App& app);
Command AddView(CLI::App& app);

// Every file (folders expanded) loaded before anything runs: a bad file fails with nothing
// written. With only_variant, the other variants are dropped (InputError if a file lacks it).
using ::xstiff::LoadScenarioFiles;  // batch/run_list.h

// Integer ranges for options. CLI::NonNegativeNumber and CLI::PositiveNumber are double ranges
// and print DBL_MAX in full (309 digits) when a value is out of range; these print
// "Value -1 not in range 0 to 1024".
// --jobs N: worker threads, 0 = one per core; more than 1024 is a typo, not a machine
constexpr int kMaxJobs = 1024;
inline const CLI::Range kJobsRange(0, kMaxJobs);

}  // namespace xstiff::cli
