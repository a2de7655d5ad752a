#include "batch/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "batch/child_run.h"
#include "common/cancellation.h"
#include "common/work_pool.h"
#include "batch/progress.h"
#include "batch/shard_marker.h"
#include "batch/temp_dir.h"
#include "common/errors.h"
#include "output/start_files.h"
#include "output/comparison.h"
#include "output/merge.h"
#include "run/run_kinds.h"
#include "record/atomic_file.h"
#include "output/run_renders.h"
#include "output/sweep_plots.h"

namespace xstiff {
namespace {

BatchRow RowFor(const VariantOutcome& o, double wall) {
  return {o.scenario.name, o.scenario.variant, StatusOf(o), wall, StatusDetail(o)};
}

}  // namespace

int BatchResult::Failed() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const BatchRow& r) {
    return r.status != RunStatus::kPassed && r.status != RunStatus::kSkipped;
  }));
}

namespace {

// One task of the batch's pool: a whole run (no starts), or some of the solver starts of a run
// split into tasks (RunKind::starts); the run itself is then finished by the task that solves
// its last starts, with every start given from its file (output/start_files.h).
struct BatchTask {
  size_t run = 0;
  std::vector<int> starts;  // the starts this task solves; empty: the whole run
  bool solver = false;      // a child-process kind (optimal control): scheduled before the rest
  double cost = 0;          // for longest-first scheduling within solver and other tasks
  bool share = false;       // a shard's share of a run's starts (RunRef::start): `merge` finishes the run
};

// How many tasks a run's `starts` go into with `jobs` workers: one per worker (at most one
// per start). A worker process costs 0.1-0.2 s to start and load its scenario file here
// (`xstiff worker` of fig10_11, fig12_13 and the λ × T sweep; 0.5-0.7 s with the machine
// loaded), against 0.2-0.4 s for one start of the double-pendulum throw, so a task per start
// would spend about as much on processes as on solving;
// one per worker keeps every worker on the run's starts, and the other runs balance the rest.
int StartTasks(int starts, int jobs) { return std::max(1, std::min(starts, jobs)); }

// Whether a run's starts become tasks of their own: when the run alone is more than one job's
// share of the batch's solver work (RunKind::cost summed over the solver runs, over the jobs),
// so that as one task it would set the batch's wall time; smaller runs are balanced by the
// others at no cost in worker processes. A single throw is split; two equal throws on two jobs
// are not (measured: fig12_13's two shoulder variants took 21 s as two tasks, 27 s with each
// split in two, the halves of a run being unequal); nor are the paper batch's throws (the
// biggest, a shoulder variant, is a seventh of their work).
bool WorthSplitting(double run_cost, double solver_work, int jobs) { return run_cost * jobs > solver_work; }

// A split run's state, shared by its start tasks: each writes only its own start's slots.
struct SplitRun {
  std::atomic<int> remaining{0};    // its tasks not yet done
  std::atomic<bool> failed{false};  // a start failed: the run fails, its other starts are not solved
  std::vector<std::string> errors;  // per start: the error that task ended with, "" if none
  std::vector<std::chrono::steady_clock::time_point> began;  // per task
};

}  // namespace

BatchResult RunBatch(const std::vector<ScenarioFile>& files, const std::vector<RunRef>& runs,
                     const BatchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BatchResult result;
  result.rows.resize(runs.size());
  std::vector<std::optional<VariantOutcome>> outcomes(runs.size());
  std::vector<RenderKeep> kept(runs.size());  // what the pictures drawn after all runs need
  const RenderRequest render{options.render_frames || options.video, options.video};
  auto scenario = [&](size_t i) -> const Scenario& { return files[runs[i].file].variants[runs[i].variant]; };
  for (size_t i = 0; i < runs.size(); ++i) result.rows[i] = {scenario(i).name, scenario(i).variant, RunStatus::kNotRun, 0, ""};

  const std::optional<OutputLayout> out =
      options.out_dir ? std::optional<OutputLayout>(OutputLayout(*options.out_dir)) : std::nullopt;
  if (out && options.shards > 0) WriteShardMarker(*out, options.shard, options.shards);  // before any run
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  auto in_child = [&](const Scenario& s) {
    return KindOf(s).child_process && jobs > 1 && !options.worker_executable.empty();
  };
  // the starts of a multistart solve as tasks of their own, in worker processes: the last one
  // to finish picks the best (ties by start index), whatever the split (solve_throw.h)
  double solver_work = 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const Scenario& s = scenario(i);
    if (KindOf(s).child_process) solver_work += KindOf(s).cost(s) / (runs[i].start >= 0 ? KindOf(s).starts(s) : 1);
  }
  auto split = [&](const Scenario& s) {
    return in_child(s) && KindOf(s).starts(s) > 1 && WorthSplitting(KindOf(s).cost(s), solver_work, jobs);
  };
  // where the starts are kept: the run's folder, or when nothing is written a scratch folder
  // for the worker processes of split runs (in process, nothing is kept then)
  std::optional<TempDir> scratch;
  for (size_t i = 0; i < runs.size() && !out && !scratch; ++i) {
    if (split(scenario(i))) scratch.emplace("xstiff_starts_");
  }
  const OutputLayout starts_layout(out ? out->root() : scratch ? scratch->path().string() : std::string());

  Progress progress(runs.size(), options.live_progress);
  auto report = [&](size_t i) {
    const Scenario& s = scenario(i);
    const BatchRow& row = result.rows[i];
    std::ostringstream line;
    line << s.name << "/" << s.variant << " " << RunStatusName(row.status) << " (" << std::fixed << std::setprecision(2)
         << row.wall_seconds << " s)" << (row.detail.empty() ? "" : ": " + row.detail);
    progress.Finished(line.str(), row.status == RunStatus::kPassed);
  };
  auto resumed = [&](size_t i) {
    if (!options.resume || !out) return false;
    const Scenario& s = scenario(i);
    std::optional<VariantOutcome> recorded = LoadRecordedOutcome(out->VariantDir(s), s);
    if (!recorded) return false;
    BatchRow& row = result.rows[i];
    row = RowFor(*recorded, 0);
    row.status = RunStatus::kSkipped;
    row.detail = "complete outputs exist";
    outcomes[i] = std::move(recorded);
    progress.Finished(s.name + "/" + s.variant + " (resumed)", true);
    return true;
  };
  // the run itself, given the starts kept in its folder (loaded when `reuse_starts`)
  auto run_variant = [&](size_t i, bool reuse_starts) {
    const Scenario& s = scenario(i);
    const bool keep = out.has_value() || scratch.has_value();
    VariantOutcome o = RunVariant(s, keep ? RunInputs{StartFileStore(starts_layout.VariantDir(s), s, reuse_starts)} : RunInputs{});
    if (out) {
      WriteVariantOutputs(out->VariantDir(s), o);
      kept[i] = WriteRunRenders(out->VariantDir(s), o, render);
    }
    o.run.recording = Recording();  // the comparison needs metrics only: memory stays flat
    return o;
  };

  // the task list; longest first (RunKind::cost, per start for a split run), so no worker starts
  // a long solve while the others run dry; rows stay in run-list order
  std::vector<BatchTask> tasks;
  std::vector<SplitRun> splits(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const Scenario& s = scenario(i);
    const double cost = KindOf(s).cost(s);
    const bool solver = KindOf(s).child_process;
    if (runs[i].start >= 0) {
      tasks.push_back({i, {runs[i].start}, solver, cost / std::max(1, KindOf(s).starts(s)), true});
      continue;
    }
    if (!split(s)) {
      tasks.push_back({i, {}, solver, cost, false});
      continue;
    }
    if (resumed(i)) continue;
    if (!options.resume) RemoveStartFiles(starts_layout.VariantDir(s));  // every start solved again
    const int starts = KindOf(s).starts(s);
    const int chunks = StartTasks(starts, jobs);
    splits[i].remaining = chunks;
    splits[i].errors.resize(starts);
    splits[i].began.resize(chunks);
    // start k in task k mod chunks: the expensive and cheap starts of a seed range mix
    std::vector<BatchTask> run_tasks(chunks, BatchTask{i, {}, solver, cost / chunks, false});
    for (int k = 0; k < starts; ++k) run_tasks[k % chunks].starts.push_back(k);
    tasks.insert(tasks.end(), run_tasks.begin(), run_tasks.end());
  }
  std::stable_sort(tasks.begin(), tasks.end(), [](const BatchTask& a, const BatchTask& b) {
    return a.solver != b.solver ? a.solver : a.cost > b.cost;
  });

  // a split run, once its last start is solved (by the task that solved it)
  auto finish_split = [&](size_t i) {
    SplitRun& sr = splits[i];
    BatchRow& row = result.rows[i];
    if (Interrupted()) return;  // not run, as a run the pool did not start
    const auto t0 = *std::min_element(sr.began.begin(), sr.began.end());
    try {
      for (size_t k = 0; k < sr.errors.size(); ++k) {
        if (!sr.errors[k].empty()) throw RunError("start " + std::to_string(k) + ": " + sr.errors[k]);
      }
      VariantOutcome o = run_variant(i, true);
      o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      row = RowFor(o, o.wall_seconds);
      outcomes[i] = std::move(o);
    } catch (const std::exception& e) {
      row.status = RunStatus::kError;
      row.detail = e.what();
    }
    report(i);
  };

  // one start of a run whose other starts other shards solve: its file only
  auto solve_share = [&](size_t i, int start) {
    const Scenario& s = scenario(i);
    const VariantFolder folder = starts_layout.VariantDir(s);
    const std::string what = "start " + std::to_string(start) + " of " + std::to_string(KindOf(s).starts(s));
    const auto t0 = std::chrono::steady_clock::now();
    BatchRow& row = result.rows[i];
    try {
      if (options.resume && (LoadRecordedOutcome(folder, s) || ReadStartFile(folder, s, start))) {
        row.status = RunStatus::kSkipped;
        row.detail = what + ": kept from an earlier run";
      } else {
        if (in_child(s)) {
          SolveStartsInChildProcess(options.worker_executable, s, folder.dir(), {start});
        } else {
          WriteStartFile(folder, s, start, KindOf(s).solve_start(s, start));
        }
        row.status = RunStatus::kPassed;
        row.detail = what + " solved; `merge` finishes the run";
      }
    } catch (const std::exception& e) {
      row.status = RunStatus::kError;
      row.detail = what + ": " + e.what();
    }
    row.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report(i);
  };

  auto run_task = [&](size_t k) {
    const BatchTask& task = tasks[k];
    const size_t i = task.run;
    const Scenario& s = scenario(i);
    if (task.share) {
      solve_share(i, task.starts.front());
      return;
    }
    if (!task.starts.empty()) {
      SplitRun& sr = splits[i];
      sr.began[task.starts.front()] = std::chrono::steady_clock::now();  // task c holds starts c, c + chunks, ...
      const VariantFolder folder = starts_layout.VariantDir(s);
      std::vector<int> to_solve;
      for (int start : task.starts) {
        if (!(options.resume && ReadStartFile(folder, s, start))) to_solve.push_back(start);
      }
      try {
        if (!sr.failed && !Interrupted() && !to_solve.empty()) {
          SolveStartsInChildProcess(options.worker_executable, s, folder.dir(), to_solve);
        }
      } catch (const std::exception& e) {
        sr.errors[to_solve.front()] = e.what();
        sr.failed = true;
      }
      // the last start's task sees every other start's slots (acquire-release on the count)
      if (sr.remaining.fetch_sub(1, std::memory_order_acq_rel) == 1) finish_split(i);
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    BatchRow& row = result.rows[i];
    try {
      if (resumed(i)) return;
      VariantOutcome o;
      if (in_child(s)) {
        // its figures are written by the child; the scenario's pictures read its CSV back
        o = RunInChildProcess(options.worker_executable, s, out ? out->VariantDir(s).dir() : "", out.has_value(), render,
                              options.resume);
      } else {
        if (out && !options.resume) RemoveStartFiles(out->VariantDir(s));  // every start solved again
        o = run_variant(i, options.resume);
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // a child's outcome is read back from its files, which hold no wall time: the parent's
      // measure of the child (start to read-back) is the run's, else the table says "(0.00 s)"
      if (in_child(s)) o.wall_seconds = seconds;
      row = RowFor(o, seconds);
      outcomes[i] = std::move(o);
    } catch (const std::exception& e) {
      row.status = RunStatus::kError;
      row.detail = e.what();
    }
    report(i);
  };
  RunTasks(tasks.size(), jobs, run_task);  // no task throws: an error is its run's row
  progress.Close();
  result.interrupted = Interrupted();

  result.files.resize(files.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    if (outcomes[i]) result.files[runs[i].file].push_back(std::move(*outcomes[i]));
  }
  if (out && options.comparisons && !result.interrupted) {
    for (size_t f = 0; f < files.size(); ++f) {
      if (result.files[f].empty()) continue;
      WriteComparison(out->ScenarioDir(files[f].name), files[f], result.files[f]);
      WriteSweepPlots(out->ScenarioDir(files[f].name), files[f], result.files[f]);
    }
    ReleaseThreadRenderers();  // the sweep plots' GL context on this thread
    WriteScenarioRenders(*out, files, kept, render, jobs);  // phase_compare.png, compare frames
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

// Why a run has no merged outputs: the shard its unit belongs to (run_list.h ShardUnits), or
// for a run whose starts the shards solved apart, the shard of its first missing start.
std::string MissingDetail(const std::vector<ScenarioFile>& files, const std::vector<RunRef>& units,
                          const std::vector<ShardMarker>& markers, const std::string& out_dir, const RunRef& r) {
  const Scenario& s = files[r.file].variants[r.variant];
  const VariantFolder merged = OutputLayout(out_dir).VariantDir(s);
  for (size_t u = 0; u < units.size(); ++u) {
    const RunRef& unit = units[u];
    if (unit.file != r.file || unit.variant != r.variant) continue;
    if (unit.start < 0) return MissingRunDetail(markers, u);
    if (!ReadStartFile(merged, s, unit.start)) {
      return "start " + std::to_string(unit.start) + ": " + MissingRunDetail(markers, u);
    }
  }
  return "every start is solved, but the run could not be finished from them";
}

}  // namespace

BatchResult MergeBatch(const std::vector<ScenarioFile>& files, const std::vector<std::string>& shard_dirs,
                       const std::string& out_dir) {
  MergedOutputs merged = MergeShardOutputs(OutputLayout(out_dir), shard_dirs, files);
  const std::vector<ShardMarker> markers = ReadShardMarkers(shard_dirs);
  BatchResult result;
  result.files.resize(files.size());
  const std::vector<RunRef> runs = AllRuns(files);
  const std::vector<RunRef> units = ShardUnits(files);  // what the shards were cut from
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunRef& r = runs[i];
    const Scenario& s = files[r.file].variants[r.variant];
    std::optional<VariantOutcome>& recorded = merged.outcomes[r.file][r.variant];
    if (!recorded) {
      result.rows.push_back({s.name, s.variant, RunStatus::kNotRun, 0, MissingDetail(files, units, markers, out_dir, r)});
      continue;
    }
    result.rows.push_back({s.name, s.variant, StatusOf(*recorded), 0, ""});
    result.files[r.file].push_back(std::move(*recorded));
  }
  return result;
}

void WriteBatchSummary(const OutputLayout& out, const BatchResult& result) {
  nlohmann::ordered_json j;
  j["runs"] = result.rows.size();
  j["failed"] = result.Failed();
  j["interrupted"] = result.interrupted;
  j["wall_seconds"] = result.wall_seconds;
  for (const BatchRow& r : result.rows) {
    j["rows"].push_back({{"scenario", r.scenario},
                         {"variant", r.variant},
                         {"status", RunStatusName(r.status)},
                         {"wall_seconds", r.wall_seconds},
                         {"detail", r.detail}});
  }
  WriteFileAtomic(out.SummaryJson(), j.dump(2) + "\n");
  WriteFileAtomic(out.SummaryMd(), "# Batch summary\n\n```\n" + BatchSummaryTable(result, 5) + "```\n");
}

std::string BatchSummaryTable(const BatchResult& result, size_t slowest) {
  std::ostringstream out;
  out << std::left << std::setw(34) << "scenario" << std::setw(30) << "variant" << std::setw(10) << "status"
      << "wall s   detail\n";
  for (const BatchRow& r : result.rows) {
    out << std::left << std::setw(34) << r.scenario << std::setw(30) << r.variant << std::setw(10)
        << RunStatusName(r.status) << std::right << std::fixed << std::setprecision(2) << std::setw(6) << r.wall_seconds
        << "   " << r.detail << "\n";
  }
  std::vector<const BatchRow*> by_time;
  for (const BatchRow& r : result.rows) by_time.push_back(&r);
  std::sort(by_time.begin(), by_time.end(), [](const BatchRow* a, const BatchRow* b) { return a->wall_seconds > b->wall_seconds; });
  out << "\n" << result.rows.size() - result.Failed() << " passed, " << result.Failed() << " failed"
      << (result.interrupted ? " (interrupted)" : "") << "; total " << std::setprecision(2) << result.wall_seconds
      << " s wall; slowest:";
  for (size_t i = 0; i < std::min(slowest, by_time.size()); ++i) {
    out << " " << by_time[i]->scenario << "/" << by_time[i]->variant << " " << by_time[i]->wall_seconds << " s;";
  }
  out << "\n";
  return out.str();
}

}  // namespace xstiff
