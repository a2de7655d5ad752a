// SIGINT / SIGTERM during a batch: the handler only sets a flag; workers stop taking new runs,
// runs in flight finish and write atomically, and the command exits non-zero. A second signal
// restores the default action, so a user can always force an exit.
#pragma once

namespace xstiff {

void InstallInterruptHandlers();
bool Interrupted();
int InterruptSignal();  // the signal received, 0 if none

}  // namespace xstiff
