// lib/batch/batch_plan: which runs split into part tasks, and the task order, from costs alone.
#include "batch/batch_plan.h"

#include <gtest/gtest.h>

namespace xstiff {
namespace {

PlannedRun Throw(double cost, int parts) { return {cost, true, parts, true, -1}; }
PlannedRun Simulation(double cost) { return {cost, false, 0, false, -1}; }

TEST(BatchPlan, AThrowThatWouldSetTheWallTimeIsSplitOneTaskPerJob) {
  // one throw of 8 starts beside simulations on 2 jobs: alone it is all the solver work
  const std::vector<PlannedRun> runs = {Simulation(10), Throw(800, 8), Simulation(30)};
  const std::vector<bool> split = SplitRuns(runs, 2);
  EXPECT_EQ(split, (std::vector<bool>{false, true, false}));
  const std::vector<BatchTask> tasks = PlanTasks(runs, split, {false, false, false}, 2);
  ASSERT_EQ(tasks.size(), 4u);  // 2 part tasks + 2 simulations
  EXPECT_EQ(tasks[0].run, 1u);  // solver tasks first
  EXPECT_EQ(tasks[0].parts, (std::vector<int>{0, 2, 4, 6}));  // part k in task k mod 2
  EXPECT_EQ(tasks[1].parts, (std::vector<int>{1, 3, 5, 7}));
  EXPECT_DOUBLE_EQ(tasks[0].cost, 400);
  EXPECT_EQ(tasks[2].run, 2u);  // then the longest simulation
  EXPECT_EQ(tasks[3].run, 0u);
}

TEST(BatchPlan, EqualThrowsOnAsManyJobsAreNotSplit) {
  // measured: fig12_13's two shoulder variants took 21 s as two tasks, 27 s split (batch_plan.h)
  const std::vector<PlannedRun> runs = {Throw(500, 8), Throw(500, 8)};
  EXPECT_EQ(SplitRuns(runs, 2), (std::vector<bool>{false, false}));
  // in process (one job, or no worker executable) nothing is split
  EXPECT_EQ(SplitRuns({{800, true, 8, false, -1}}, 2), (std::vector<bool>{false}));
}

TEST(BatchPlan, AResumedSplitRunHasNoTaskAndAShardsShareIsItsOwnTask) {
  const std::vector<PlannedRun> runs = {Throw(800, 4), {800, true, 4, true, 2}};
  const std::vector<BatchTask> tasks = PlanTasks(runs, {true, false}, {true, false}, 2);
  ASSERT_EQ(tasks.size(), 1u);  // run 0 resumed
  EXPECT_TRUE(tasks[0].share);
  EXPECT_EQ(tasks[0].parts, (std::vector<int>{2}));
  EXPECT_DOUBLE_EQ(tasks[0].cost, 200);  // a part's share of its run
  EXPECT_EQ(PartTasks(3, 8), 3);  // at most one task per part
  EXPECT_EQ(PartTasks(0, 2), 1);
}

}  // namespace
}  // namespace xstiff
