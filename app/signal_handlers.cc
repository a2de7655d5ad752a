#include "signal_handlers.h"

#include <csignal>

#include "common/cancellation.h"

namespace xstiff::cli {
namespace {

extern "C" void OnSignal(int signal) {
  RequestCancellation(signal);
  ArmCancellationWatchdog();  // whatever does not poll within 1 s is cut short
  std::signal(signal, SIG_DFL);
}

}  // namespace

int InterruptedExitCode() { return 128 + InterruptSignal(); }

void InstallInterruptHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

}  // namespace xstiff::cli
