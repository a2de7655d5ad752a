// The CLI's parsing and dispatch, apart from main() so that a test or the CLI fuzzer
// (fuzz/cli_fuzzer.cc) can run a command line in-process: it returns the exit code and never
// exits the process itself.
#include <mujoco/mujoco.h>

#include <iostream>
#include <map>

#include "commands.h"
#include "common/cancellation.h"
#include "common/errors.h"
#include "signal_handlers.h"

namespace xstiff::cli {
namespace {

bool KnownVerb(CLI::App& app, const std::string& verb) {
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == verb) return true;
  }
  return false;
}

// the verbs --help lists (the internal `worker` is hidden)
std::string VerbList(CLI::App& app) {
  std::string list;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_group().empty()) continue;
    list += (list.empty() ? "" : ", ") + sub->get_name();
  }
  return list;
}

}  // namespace

int RunCommandLine(int argc, char** argv) {
  CLI::App app{"xstiff: cross-coupling stiffness testbed (Ossadnik & Haddadin) on MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(XSTIFF_VERSION) + " (MuJoCo " + mj_versionString() + ")");
  std::map<CLI::App*, Command> commands;
  auto add = [&](Command (*adder)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    Command command = adder(app);
    commands[app.get_subcommands({})[before]] = command;
  };
  add(AddRun);
  add(AddCheck);
  add(AddBatch);
  add(AddMerge);
  add(AddReport);
  add(AddModes);
  add(AddBench);
  add(AddWorker);
  add(AddAdapt);
  add(AddView);

  // a verb CLI11 does not know: say so by name (CLI11 would only say "A subcommand is
  // required" or that the argument was not expected)
  if (const std::string verb = argc > 1 ? argv[1] : ""; verb.empty() || verb[0] != '-') {
    if (!KnownVerb(app, verb)) {
      std::cerr << "error: " << (verb.empty() ? "no command given" : "unknown command '" + verb + "'")
                << "; expected one of: " << VerbList(app) << " (xstiff --help lists them)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, command] : commands) {
      if (sub->parsed()) return command();
    }
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    // stopped by SIGINT / SIGTERM: 128 + the signal, as a shell reports it (docs/reliability.md)
    return Interrupted() ? InterruptedExitCode() : 1;
  }
  return 2;
}

}  // namespace xstiff::cli
