// Cancellation of the runs in flight: a process-wide flag set by SIGINT / SIGTERM (the handlers
// are installed by the CLI, app/signal_handlers.cc) and polled by every loop that can take long:
// the stepping loops (free run, replay, virtual coupling), Ipopt's iteration callback, the frame
// loop and the batch workers. A run in flight stops within one step or iteration and is not
// written (a run is written only when it completed, atomically).
#pragma once

namespace xstiff {

// Async-signal-safe: only stores the signal number. The first request wins.
void RequestCancellation(int signal);

// The backstop behind the polls, armed by the signal handler: if the process still runs
// kCancellationWatchdogSeconds after the signal (stuck in code that cannot poll: MuJoCo
// compiling a model, one big Eigen solve), it says so on stderr and exits at once with 128 +
// the signal. Outputs stay whole (each is written to a temporary name, then renamed); a
// temporary file may be left. Async-signal-safe (sigaction, alarm).
constexpr unsigned kCancellationWatchdogSeconds = 1;
void ArmCancellationWatchdog();

bool Interrupted();
int InterruptSignal();  // the signal received, 0 if none

// Throws RunError("interrupted by signal N<where>") once a signal arrived; `where` says how far
// the run got (e.g. " at t = 1.2 s"). Cheap: one flag read.
void ThrowIfInterrupted(const char* where = "");
void ThrowIfInterrupted(double sim_time);

}  // namespace xstiff
