#include "common/cancellation.h"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <sstream>
#include <string>

#include "common/errors.h"

namespace xstiff {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnWatchdog(int) {
  static const char kMessage[] = "xstiff: still running 1 s after the interrupt; exiting now\n";
  (void)!::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  ::_exit(128 + (g_signal != 0 ? g_signal : SIGTERM));
}

}  // namespace

void ArmCancellationWatchdog() {
  struct sigaction action {};
  action.sa_handler = OnWatchdog;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGALRM, &action, nullptr);
  ::alarm(kCancellationWatchdogSeconds);
}

void RequestCancellation(int signal) {
  if (g_signal == 0) g_signal = signal;
}

bool Interrupted() { return g_signal != 0; }
int InterruptSignal() { return g_signal; }

void ThrowIfInterrupted(const char* where) {
  if (g_signal != 0) throw RunError("interrupted by signal " + std::to_string(g_signal) + where);
}

void ThrowIfInterrupted(double sim_time) {
  if (g_signal == 0) return;
  std::ostringstream where;
  where << " at t = " << sim_time << " s; nothing written for this run";
  ThrowIfInterrupted(where.str().c_str());
}

}  // namespace xstiff
