#include "batch/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <numeric>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "batch/child_run.h"
#include "common/cancellation.h"
#include "common/work_pool.h"
#include "batch/progress.h"
#include "batch/shard_marker.h"
#include "batch/temp_dir.h"
#include "common/errors.h"
#include "batch/batch_plan.h"
#include "output/part_files.h"
#include "output/run_outputs.h"
#include "output/comparison.h"
#include "output/merge.h"
#include "output/no_links.h"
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

// A part-split run's state, shared by its part tasks: each writes only its own parts' slots.
struct SplitRun {
  std::atomic<int> remaining{0};    // its tasks not yet done
  std::atomic<bool> failed{false};  // a part failed: the run fails, its other parts are not solved
  std::vector<std::string> errors;  // per part: the error that task ended with, "" if none
  std::vector<std::chrono::steady_clock::time_point> began;  // per task
};

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One batch from plan to summary. Each task (batch_plan.h) is a whole run, in this process or
// a worker process, or some parts of a run; the run list's rows, outcomes and pictures are
// filled in by the task that finishes each run. No method throws: an error is its run's row.
class BatchExecution {
 public:
  BatchExecution(const std::vector<ScenarioFile>& files, const std::vector<RunRef>& runs, const BatchOptions& options)
      : files_(files), runs_(runs), options_(options), outcomes_(runs.size()), kept_(runs.size()), splits_(runs.size()),
        progress_(runs.size(), options.live_progress, options.live_frames) {
    result_.rows.resize(runs.size());
    for (size_t i = 0; i < runs.size(); ++i) result_.rows[i] = {S(i).name, S(i).variant, RunStatus::kNotRun, 0, ""};
    if (options.out_dir) out_.emplace(*options.out_dir);
    if (out_ && options.shards > 0) WriteShardMarker(*out_, options.shard, options.shards);  // before any run
    jobs_ = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

  int jobs() const { return jobs_; }

  std::vector<BatchTask> Plan() {
    std::vector<PlannedRun> planned;
    for (size_t i = 0; i < runs_.size(); ++i) {
      const RunKind& kind = KindOf(S(i));
      planned.push_back({kind.cost(S(i)), kind.child_process, kind.PartCount(S(i)), InWorker(i), runs_[i].part});
    }
    split_ = SplitRuns(planned, jobs_);
    // where parts are kept: the run's folder, or when nothing is written a scratch folder for
    // the worker processes of split runs (in process, nothing is kept then)
    if (!out_ && std::find(split_.begin(), split_.end(), true) != split_.end()) scratch_.emplace("xstiff_starts_");
    parts_layout_.emplace(out_ ? out_->root() : scratch_ ? scratch_->path().string() : std::string());
    std::vector<bool> skip(runs_.size(), false);
    for (size_t i = 0; i < runs_.size(); ++i) {
      if (!split_[i] || runs_[i].part >= 0) continue;
      skip[i] = Resumed(i);
      if (skip[i]) continue;
      if (!options_.resume) RemovePartFiles(PartsDir(i), S(i));  // every part solved again
      const int parts = planned[i].parts, chunks = PartTasks(parts, jobs_);
      splits_[i].remaining = chunks;
      splits_[i].errors.resize(parts);
      splits_[i].began.resize(chunks);
    }
    return PlanTasks(planned, split_, skip, jobs_);
  }

  void Run(const BatchTask& task) {
    if (task.share) {
      SolveShare(task.run, task.parts.front());
    } else if (!task.parts.empty()) {
      SolveSplitParts(task);
    } else {
      RunWhole(task.run);
    }
  }

  BatchResult Finish() {
    progress_.Close();
    result_.interrupted = Interrupted();
    result_.files.resize(files_.size());
    for (size_t i = 0; i < runs_.size(); ++i) {
      if (outcomes_[i]) result_.files[runs_[i].file].push_back(std::move(*outcomes_[i]));
    }
    std::vector<std::string> notes;
    for (const RenderKeep& k : kept_) notes.insert(notes.end(), k.notes.begin(), k.notes.end());
    if (out_ && options_.comparisons && !result_.interrupted) {
      for (size_t f = 0; f < files_.size(); ++f) {
        if (result_.files[f].empty()) continue;
        WriteComparison(out_->ScenarioDir(files_[f].name), files_[f], result_.files[f]);
        const std::vector<std::string> plotted = WriteSweepPlots(out_->ScenarioDir(files_[f].name), files_[f], result_.files[f]);
        notes.insert(notes.end(), plotted.begin(), plotted.end());
      }
      ReleaseThreadRenderers();  // the sweep plots' GL context on this thread
      // phase_compare.png, the paper-layout figures, compare frames
      const std::vector<std::string> drawn = WriteScenarioRenders(*out_, files_, kept_, Render(), jobs_);
      notes.insert(notes.end(), drawn.begin(), drawn.end());
    }
    std::set<std::string> printed;  // each note once (a video ffmpeg could not make: not once per run)
    for (const std::string& note : notes) {
      if (printed.insert(note).second) progress_.Note(note);
    }
    return std::move(result_);
  }

 private:
  const Scenario& S(size_t i) const { return files_[runs_[i].file].variants[runs_[i].variant]; }
  RenderRequest Render() {
    RenderRequest request{options_.render_frames || options_.video, options_.video, {}};
    if (progress_.live_frames()) {
      request.progress = [this](const std::string& what, size_t done, size_t total) { progress_.Frames(what, done, total); };
    }
    return request;
  }
  bool InWorker(size_t i) const {
    return KindOf(S(i)).child_process && jobs_ > 1 && !options_.worker_executable.empty();
  }
  VariantFolder PartsDir(size_t i) const { return parts_layout_->VariantDir(S(i)); }
  std::string PartNamed(size_t i, int part) const { return std::string(KindOf(S(i)).parts.name) + " " + std::to_string(part); }

  void Report(size_t i) {
    const BatchRow& row = result_.rows[i];
    std::ostringstream line;
    line << S(i).name << "/" << S(i).variant << " " << RunStatusName(row.status) << " (" << std::fixed
         << std::setprecision(2) << row.wall_seconds << " s)" << (row.detail.empty() ? "" : ": " + row.detail);
    progress_.Finished(line.str(), row.status == RunStatus::kPassed);
  }

  void Done(size_t i, VariantOutcome o, double seconds) {
    for (const std::string& note : o.run.notes) progress_.Note(note);
    if (!o.undecidable.empty() && o.run.notes.empty()) {  // read back from a worker's files: its notes stayed there
      progress_.Note(S(i).name + "/" + S(i).variant + ": metrics not decidable: the recording does not resolve them, "
                     "or a limit or contact acted (metrics.json `warnings` says which)");
    }
    result_.rows[i] = RowFor(o, seconds);
    outcomes_[i] = std::move(o);
  }

  void Failed(size_t i, const std::string& detail) {
    result_.rows[i].status = RunStatus::kError;
    result_.rows[i].detail = detail;
  }

  // run i with complete, not stale outputs already there (--resume): its row says so
  bool Resumed(size_t i) {
    if (!options_.resume || !out_) return false;
    std::optional<VariantOutcome> recorded = LoadRecordedOutcome(out_->VariantDir(S(i)), S(i));
    if (!recorded) return false;
    BatchRow& row = result_.rows[i];
    row = RowFor(*recorded, 0);
    row.status = RunStatus::kSkipped;
    row.detail = "complete outputs exist";
    outcomes_[i] = std::move(recorded);
    progress_.Finished(S(i).name + "/" + S(i).variant + " (resumed)", true);
    return true;
  }

  // The run in this process, through output/run_outputs.h; its parts from its folder's files
  // when `reuse_parts`.
  VariantOutcome RunHere(size_t i, bool reuse_parts) {
    RunOutputs where;
    if (out_) where.folder = out_->VariantDir(S(i));
    if (scratch_) where.parts = PartsDir(i);
    where.render = Render();
    where.reuse_parts = reuse_parts;
    WrittenRun written = RunWriteDraw(S(i), where);
    kept_[i] = std::move(written.keep);
    return std::move(written.outcome);
  }

  void RunWhole(size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      if (Resumed(i)) return;
      VariantOutcome o;
      if (InWorker(i)) {
        // its figures are written by the worker; the scenario's pictures read its CSV back
        o = RunInChildProcess(options_.worker_executable, S(i), out_ ? out_->VariantDir(S(i)).dir() : "",
                              out_.has_value(), Render(), options_.resume);
      } else {
        o = RunHere(i, options_.resume);
      }
      const double seconds = SecondsSince(t0);
      // a worker's outcome is read back from its files, which hold no wall time: the parent's
      // measure of the worker (start to read-back) is the run's, else the table says "(0.00 s)"
      if (InWorker(i)) o.wall_seconds = seconds;
      Done(i, std::move(o), seconds);
    } catch (const std::exception& e) {
      Failed(i, e.what());
    }
    Report(i);
  }

  // Some parts of a split run, in one worker process; the task that finishes last finishes the run.
  void SolveSplitParts(const BatchTask& task) {
    const size_t i = task.run;
    SplitRun& sr = splits_[i];
    sr.began[task.parts.front()] = std::chrono::steady_clock::now();  // task c holds parts c, c + chunks, ...
    std::vector<int> to_solve;
    for (int part : task.parts) {
      if (!(options_.resume && ReadPartFile(PartsDir(i), S(i), part))) to_solve.push_back(part);
    }
    try {
      if (!sr.failed && !Interrupted() && !to_solve.empty()) {
        SolvePartsInChildProcess(options_.worker_executable, S(i), PartsDir(i).dir(), to_solve);
      }
    } catch (const std::exception& e) {
      sr.errors[to_solve.front()] = e.what();
      sr.failed = true;
    }
    // the last part's task sees every other part's slots (acquire-release on the count)
    if (sr.remaining.fetch_sub(1, std::memory_order_acq_rel) == 1) FinishSplit(i);
  }

  void FinishSplit(size_t i) {
    if (Interrupted()) return;  // not run, as a run the pool did not start
    const SplitRun& sr = splits_[i];
    const auto t0 = *std::min_element(sr.began.begin(), sr.began.end());
    try {
      for (size_t k = 0; k < sr.errors.size(); ++k) {
        if (!sr.errors[k].empty()) throw RunError(PartNamed(i, static_cast<int>(k)) + ": " + sr.errors[k]);
      }
      VariantOutcome o = RunHere(i, true);
      const double seconds = SecondsSince(t0);
      o.wall_seconds = seconds;
      Done(i, std::move(o), seconds);
    } catch (const std::exception& e) {
      Failed(i, e.what());
    }
    Report(i);
  }

  // One part of a run whose other parts other shards solve: its file only.
  void SolveShare(size_t i, int part) {
    const Scenario& s = S(i);
    const VariantFolder folder = PartsDir(i);
    const std::string what = PartNamed(i, part) + " of " + std::to_string(KindOf(s).PartCount(s));
    const auto t0 = std::chrono::steady_clock::now();
    BatchRow& row = result_.rows[i];
    try {
      if (options_.resume && (LoadRecordedOutcome(folder, s) || ReadPartFile(folder, s, part))) {
        row.status = RunStatus::kSkipped;
        row.detail = what + ": kept from an earlier run";
      } else {
        if (InWorker(i)) {
          SolvePartsInChildProcess(options_.worker_executable, s, folder.dir(), {part});
        } else {
          const SolvedPart solved = KindOf(s).parts.solve(s, part);
          progress_.Note(solved.note);
          WritePartFile(folder, s, part, solved.result);
        }
        row.status = RunStatus::kPassed;
        row.detail = what + " solved; `merge` finishes the run";
      }
    } catch (const std::exception& e) {
      row.status = RunStatus::kError;
      row.detail = what + ": " + e.what();
    }
    row.wall_seconds = SecondsSince(t0);
    Report(i);
  }

  const std::vector<ScenarioFile>& files_;
  const std::vector<RunRef>& runs_;
  const BatchOptions& options_;
  BatchResult result_;
  std::vector<std::optional<VariantOutcome>> outcomes_;
  std::vector<RenderKeep> kept_;  // what the pictures drawn after all runs need
  std::vector<SplitRun> splits_;
  std::vector<bool> split_;
  std::optional<OutputLayout> out_, parts_layout_;
  std::optional<TempDir> scratch_;
  Progress progress_;
  int jobs_ = 1;
};

// InputError (exit 2, before anything is written) if a scenario's folder under `root`, or
// anything in it, is a link: a writer would write through it, a reader read through it.
void RefuseLinksInScenarioFolders(const std::string& root, const std::vector<ScenarioFile>& files,
                                  const std::string& what) {
  const OutputLayout layout(root);
  for (const ScenarioFile& f : files) RefuseLinksBelow(root, layout.ScenarioDir(f.name).dir(), what);
}

}  // namespace

BatchResult RunBatch(const std::vector<ScenarioFile>& files, const std::vector<RunRef>& runs,
                     const BatchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.out_dir) RefuseLinksInScenarioFolders(*options.out_dir, files, "output folder");
  BatchExecution batch(files, runs, options);
  const std::vector<BatchTask> tasks = batch.Plan();
  RunTasks(tasks.size(), batch.jobs(), [&](size_t k) { batch.Run(tasks[k]); });
  BatchResult result = batch.Finish();
  result.wall_seconds = SecondsSince(start);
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
    if (unit.part < 0) return MissingRunDetail(markers, u);
    if (!ReadPartFile(merged, s, unit.part)) {
      return std::string(KindOf(s).parts.name) + " " + std::to_string(unit.part) + ": " + MissingRunDetail(markers, u);
    }
  }
  return "every " + std::string(KindOf(s).parts.name) + " is solved, but the run could not be finished from them";
}

}  // namespace

BatchResult MergeBatch(const std::vector<ScenarioFile>& files, const std::vector<std::string>& shard_dirs,
                       const std::string& out_dir) {
  RefuseLinksInScenarioFolders(out_dir, files, "output folder");
  for (const std::string& shard : shard_dirs) {
    RefuseLinksInScenarioFolders(shard, files, "shard folder");
    RefuseLinksBelow(shard, OutputLayout(shard).ShardJson(), "shard folder");  // read for the missing runs' shards
  }
  MergedOutputs merged = MergeShardOutputs(OutputLayout(out_dir), shard_dirs, files);
  const std::vector<ShardMarker> markers = ReadShardMarkers(shard_dirs);
  BatchResult result;
  result.notes = merged.notes;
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
  // each column as wide as its longest entry and two spaces: a long variant name (a sweep point,
  // "gravity_aware_small_lambda=30") never runs into its status
  size_t scenario = std::string("scenario").size(), variant = std::string("variant").size();
  size_t status = std::string("status").size();
  for (const BatchRow& r : result.rows) {
    scenario = std::max(scenario, r.scenario.size());
    variant = std::max(variant, r.variant.size());
    status = std::max(status, std::string(RunStatusName(r.status)).size());
  }
  const int ws = static_cast<int>(scenario + 2), wv = static_cast<int>(variant + 2), wt = static_cast<int>(status + 2);
  out << std::left << std::setw(ws) << "scenario" << std::setw(wv) << "variant" << std::setw(wt) << "status"
      << "wall s   detail\n";
  for (const BatchRow& r : result.rows) {
    out << std::left << std::setw(ws) << r.scenario << std::setw(wv) << r.variant << std::setw(wt)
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
