// xstiff: the process around the CLI (app/command_line.cc parses and dispatches).
#include <csignal>

#include "commands.h"
#include "common/mujoco_handlers.h"

int main(int argc, char** argv) {
  xstiff::InstallMujocoHandlers();
  // a file-size limit (ulimit -f) must fail the write with EFBIG and a message naming the
  // file, not kill the process with SIGXFSZ and leave its temporary file behind
  std::signal(SIGXFSZ, SIG_IGN);
  return xstiff::cli::RunCommandLine(argc, argv);
}
