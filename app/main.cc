#include <mujoco/mujoco.h>

#include <csignal>
#include <iostream>
#include <map>

#include "commands.h"
#include "common/errors.h"
#include "common/mujoco_handlers.h"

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
    return 1;
  }
  return 2;
}
