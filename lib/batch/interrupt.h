// SIGINT / SIGTERM during `run`, `check` or `batch`: the handler only sets a flag. Workers stop
// taking new runs; the stepping loops (core, replay, virtual coupling), Ipopt's iteration
// callback and the frame loop poll it, so a run in flight stops within one step or iteration
// and is not written (a run is written only when it completed, atomically). The command exits
// with code 1. A second signal restores the default action, so a user can always force an exit.
#pragma once

namespace xstiff {

void InstallInterruptHandlers();
bool Interrupted();
int InterruptSignal();  // the signal received, 0 if none

// Throws RunError("interrupted by signal N<where>") once a signal arrived; `where` says how far
// the run got (e.g. " at t = 1.2 s"). Cheap: one flag read.
void ThrowIfInterrupted(const char* where = "");
void ThrowIfInterrupted(double sim_time);

}  // namespace xstiff
