#include "batch/batch_runner.h"

#include <algorithm>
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

BatchResult RunBatch(const std::vector<ScenarioFile>& files, const std::vector<RunRef>& runs,
                     const BatchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BatchResult result;
  result.rows.resize(runs.size());
  std::vector<std::optional<VariantOutcome>> outcomes(runs.size());
  std::vector<RenderKeep> kept(runs.size());  // what the pictures drawn after all runs need
  const RenderRequest render{options.render_frames || options.video, options.video};
  for (size_t i = 0; i < runs.size(); ++i) {
    const Scenario& s = files[runs[i].file].variants[runs[i].variant];
    result.rows[i] = {s.name, s.variant, RunStatus::kNotRun, 0, ""};
  }

  const std::optional<OutputLayout> out =
      options.out_dir ? std::optional<OutputLayout>(OutputLayout(*options.out_dir)) : std::nullopt;
  if (out && options.shards > 0) WriteShardMarker(*out, options.shard, options.shards);  // before any run
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  auto in_child = [&](const Scenario& s) {
    return KindOf(s).child_process && jobs > 1 && !options.worker_executable.empty();
  };
  // longest first (RunKind::cost), so no worker starts a long solve while the others run dry;
  // rows stay in run-list order
  std::vector<size_t> order(runs.size());
  std::iota(order.begin(), order.end(), 0);
  auto cost = [&](size_t i) {
    const Scenario& s = files[runs[i].file].variants[runs[i].variant];
    return KindOf(s).cost(s);
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cost(a) > cost(b); });

  // task k runs order[k] and writes only its slots i: rows, outcomes and kept
  Progress progress(runs.size(), options.live_progress);
  auto run_one = [&](size_t k) {
    const size_t i = order[k];
    const Scenario& s = files[runs[i].file].variants[runs[i].variant];
    const auto t0 = std::chrono::steady_clock::now();
    BatchRow& row = result.rows[i];
    try {
      if (options.resume && out) {
        if (auto recorded = LoadRecordedOutcome(out->VariantDir(s), s)) {
          row = RowFor(*recorded, 0);
          row.status = RunStatus::kSkipped;
          row.detail = "complete outputs exist";
          outcomes[i] = std::move(recorded);
          progress.Finished(s.name + "/" + s.variant + " (resumed)", true);
          return;
        }
      }
      VariantOutcome o;
      if (in_child(s)) {
        // its figures are written by the child; the scenario's pictures read its CSV back
        o = RunInChildProcess(options.worker_executable, s, out ? out->VariantDir(s).dir() : "", out.has_value(), render);
      } else {
        o = RunVariant(s);
        if (out) {
          WriteVariantOutputs(out->VariantDir(s), o);
          kept[i] = WriteRunRenders(out->VariantDir(s), o, render);
        }
        o.run.recording = Recording();  // the comparison needs metrics only: memory stays flat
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
    std::ostringstream line;
    line << s.name << "/" << s.variant << " " << RunStatusName(row.status) << " (" << std::fixed << std::setprecision(2)
         << row.wall_seconds << " s)" << (row.detail.empty() ? "" : ": " + row.detail);
    progress.Finished(line.str(), row.status == RunStatus::kPassed);
  };
  RunTasks(runs.size(), jobs, run_one);  // no task throws: an error is its run's row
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

BatchResult MergeBatch(const std::vector<ScenarioFile>& files, const std::vector<std::string>& shard_dirs,
                       const std::string& out_dir) {
  MergedOutputs merged = MergeShardOutputs(OutputLayout(out_dir), shard_dirs, files);
  const std::vector<ShardMarker> markers = ReadShardMarkers(shard_dirs);
  BatchResult result;
  result.files.resize(files.size());
  const std::vector<RunRef> runs = AllRuns(files);
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunRef& r = runs[i];
    const Scenario& s = files[r.file].variants[r.variant];
    std::optional<VariantOutcome>& recorded = merged.outcomes[r.file][r.variant];
    if (!recorded) {
      result.rows.push_back({s.name, s.variant, RunStatus::kNotRun, 0, MissingRunDetail(markers, i)});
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
