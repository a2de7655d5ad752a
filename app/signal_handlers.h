// SIGINT / SIGTERM during `run`, `check`, `batch` or `worker`: the handler only records the
// signal (common/cancellation.h), so runs in flight stop within a step and are not written.
// A second signal gets the default action, so a user can always force an exit.
#pragma once

namespace xstiff::cli {

void InstallInterruptHandlers();

}  // namespace xstiff::cli
