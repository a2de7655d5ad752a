// SIGINT / SIGTERM during `run`, `check`, `batch` or `worker`: the handler only records the
// signal (common/cancellation.h), so runs in flight stop within a step and are not written.
// A second signal gets the default action, so a user can always force an exit. The command
// then exits with InterruptedExitCode(); a process still running 1 s after the first signal
// exits with it at once (ArmCancellationWatchdog).
#pragma once

namespace xstiff::cli {

void InstallInterruptHandlers();

// The exit code of a command stopped by a signal: 128 + the signal number, the shell's
// convention (130 for SIGINT, 143 for SIGTERM), so a script or a scheduler can tell an
// interrupted run from a failed one (1). Call only once Interrupted().
int InterruptedExitCode();

}  // namespace xstiff::cli
