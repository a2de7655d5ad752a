// lib/common/work_pool: the one thread pool (batch runs, scenario pictures). Once cancellation
// is requested, in a child process: tests/e2e/work_pool_test.cc.
#include "common/work_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>


namespace xstiff {
namespace {

std::vector<size_t> Squares(size_t count, int threads) {
  std::vector<size_t> out(count, 0);
  std::vector<int> calls(count, 0);
  EXPECT_EQ(RunTasks(count, threads, [&](size_t i) {
              out[i] = i * i;
              ++calls[i];  // slot i is task i's alone: no lock needed
            }),
            count);
  for (size_t i = 0; i < count; ++i) EXPECT_EQ(calls[i], 1) << "task " << i;
  return out;
}

TEST(WorkPool, RunsEveryTaskOnceWhateverTheThreadCount) {
  const std::vector<size_t> one = Squares(200, 1);
  EXPECT_EQ(one[13], 169u);
  EXPECT_EQ(Squares(200, 3), one);
  EXPECT_EQ(Squares(200, 16), one);
  EXPECT_EQ(Squares(200, 0), one);  // fewer than one thread: one
  EXPECT_TRUE(Squares(0, 4).empty());
}

TEST(WorkPool, StartsNoMoreThreadsThanTasksAndEndsEachOnce) {
  std::mutex mutex;
  std::set<std::thread::id> ran_on, ended_on;
  int ends = 0;
  RunTasks(
      3, 8,
      [&](size_t) {
        std::lock_guard<std::mutex> lock(mutex);
        ran_on.insert(std::this_thread::get_id());
      },
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        ended_on.insert(std::this_thread::get_id());
        ++ends;
      });
  EXPECT_EQ(ends, 3);  // min(8 threads, 3 tasks)
  EXPECT_EQ(ended_on.size(), 3u);
  EXPECT_EQ(ended_on.count(std::this_thread::get_id()), 0u);  // the pool's own threads
  for (const std::thread::id& id : ran_on) EXPECT_EQ(ended_on.count(id), 1u);
}

TEST(WorkPool, AFailingTaskStopsNoOtherAndTheLowestNumberedErrorIsThrown) {
  for (int threads : {1, 4}) {
    std::atomic<int> ran{0};
    try {
      RunTasks(20, threads, [&](size_t i) {
        ++ran;
        if (i == 12 || i == 5) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "nothing thrown";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 5");
    }
    EXPECT_EQ(ran.load(), 20) << threads << " threads";
  }
}

}  // namespace
}  // namespace xstiff
