#include "batch/batch_plan.h"

#include <algorithm>

namespace xstiff {

std::vector<bool> SplitRuns(const std::vector<PlannedRun>& runs, int jobs) {
  double solver_work = 0;
  for (const PlannedRun& r : runs) {
    if (r.solver) solver_work += r.cost / (r.share >= 0 ? std::max(1, r.parts) : 1);
  }
  std::vector<bool> split(runs.size(), false);
  for (size_t i = 0; i < runs.size(); ++i) {
    const PlannedRun& r = runs[i];
    split[i] = r.in_worker && r.parts > 1 && r.cost * jobs > solver_work;
  }
  return split;
}

int PartTasks(int parts, int jobs) { return std::max(1, std::min(parts, jobs)); }

std::vector<BatchTask> PlanTasks(const std::vector<PlannedRun>& runs, const std::vector<bool>& split,
                                 const std::vector<bool>& skip, int jobs) {
  std::vector<BatchTask> tasks;
  for (size_t i = 0; i < runs.size(); ++i) {
    const PlannedRun& r = runs[i];
    if (r.share >= 0) {
      tasks.push_back({i, {r.share}, r.solver, r.cost / std::max(1, r.parts), true});
    } else if (!split[i]) {
      tasks.push_back({i, {}, r.solver, r.cost, false});
    } else if (!skip[i]) {
      const int chunks = PartTasks(r.parts, jobs);
      std::vector<BatchTask> run_tasks(chunks, BatchTask{i, {}, r.solver, r.cost / chunks, false});
      for (int k = 0; k < r.parts; ++k) run_tasks[k % chunks].parts.push_back(k);
      tasks.insert(tasks.end(), run_tasks.begin(), run_tasks.end());
    }
  }
  std::stable_sort(tasks.begin(), tasks.end(), [](const BatchTask& a, const BatchTask& b) {
    return a.solver != b.solver ? a.solver : a.cost > b.cost;
  });
  return tasks;
}

}  // namespace xstiff
