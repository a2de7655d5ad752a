// One small pool of threads for the whole program: the batch's run workers (lib/batch) and the
// threads that draw the scenario-level pictures (lib/output/run_renders.cc). Tasks are numbered
// 0..count-1 and each writes only into its own numbered slot, so what a pool computes does not
// depend on the number of threads or on timing. The threads are made for one call and joined
// before it returns: thread_local state (a render thread's GL context, render/gl_context.h)
// lives for that thread's tasks and ends with them.
#pragma once

#include <cstddef>
#include <functional>

namespace xstiff {

// Runs task(i) for every i in 0..count-1, started in that order, on min(threads, count) new
// threads (fewer than one thread counts as one). Once Interrupted() (common/cancellation.h) no
// further task is started; those running finish or stop on their own. A task that throws does
// not stop the others: once all threads are joined, the exception of the lowest-numbered task
// that threw is rethrown. `thread_end`, when given, runs on each thread after its last task.
// Returns how many tasks were started (count unless interrupted).
size_t RunTasks(size_t count, int threads, const std::function<void(size_t)>& task,
                const std::function<void()>& thread_end = nullptr);

}  // namespace xstiff
