#include "common/work_pool.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "common/cancellation.h"

namespace xstiff {

size_t RunTasks(size_t count, int threads, const std::function<void(size_t)>& task,
                const std::function<void()>& thread_end) {
  std::atomic<size_t> next{0};
  std::atomic<size_t> started{0};
  std::vector<std::exception_ptr> errors(count);  // by task: the lowest-numbered is rethrown
  auto work = [&] {
    for (;;) {
      if (Interrupted()) break;
      const size_t i = next++;
      if (i >= count) break;
      ++started;
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
    if (thread_end) thread_end();
  };
  std::vector<std::thread> pool;
  const size_t n = std::min(count, static_cast<size_t>(std::max(1, threads)));
  for (size_t t = 0; t < n; ++t) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return started;
}

}  // namespace xstiff
