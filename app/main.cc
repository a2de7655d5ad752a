#include <mujoco/mujoco.h>

#include <csignal>
#include <iostream>
#include <map>

#include "commands.h"
#include "common/cancellation.h"
#include "common/errors.h"
#include "signal_handlers.h"
#include "common/mujoco_handlers.h"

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

int main(int argc, char** argv) {
  xstiff::InstallMujocoHandlers();
  // a file-size limit (ulimit -f) must fail the write with EFBIG and a message naming the
  // file, not kill the process with SIGXFSZ and leave its temporary file behind
  std::signal(SIGXFSZ, SIG_IGN);

  CLI::App app{"xstiff: cross-coupling stiffness testbed (Ossadnik & Haddadin) on MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(XSTIFF_VERSION) + " (MuJoCo " + mj_versionString() + ")");
  std::map<CLI::App*, xstiff::cli::Command> commands;
  auto add = [&](xstiff::cli::Command (*adder)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    xstiff::cli::Command command = adder(app);
    commands[app.get_subcommands({})[before]] = command;
  };
  add(xstiff::cli::AddRun);
  add(xstiff::cli::AddCheck);
  add(xstiff::cli::AddBatch);
  add(xstiff::cli::AddMerge);
  add(xstiff::cli::AddReport);
  add(xstiff::cli::AddModes);
  add(xstiff::cli::AddBench);
  add(xstiff::cli::AddWorker);
  add(xstiff::cli::AddAdapt);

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
  } catch (const xstiff::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    // stopped by SIGINT / SIGTERM: 128 + the signal, as a shell reports it (docs/reliability.md)
    return xstiff::Interrupted() ? xstiff::cli::InterruptedExitCode() : 1;
  }
  return 2;
}
