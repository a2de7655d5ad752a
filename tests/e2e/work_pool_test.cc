// lib/common/work_pool once cancellation is requested, in a child process (a death test: the
// flag cannot be cleared). The pool itself: tests/unit/common/work_pool_test.cc.
#include "common/work_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "common/cancellation.h"

namespace xstiff {
namespace {

// The cancellation flag cannot be cleared, so this runs in a child process.
TEST(WorkPool, StartsNoTaskOnceInterrupted) {
  EXPECT_EXIT(
      {
        std::atomic<int> ran{0};
        const size_t started = RunTasks(10, 1, [&](size_t i) {
          ++ran;
          if (i == 2) RequestCancellation(15);  // the task running finishes, no other starts
        });
        std::exit(started == 3 && ran == 3 ? 0 : 1);
      },
      testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace xstiff
