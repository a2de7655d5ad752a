// Runs a list of scenario variants on a pool of worker threads (common/work_pool.h), one MuJoCo
// model/data per run. A failing or diverging run does not stop the others. Outputs depend only
// on each run's scenario, never on the thread count or order (tests compare --jobs 1 and
// --jobs 8 byte for byte).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch/run_list.h"
#include "output/variant_outputs.h"

namespace xstiff {

struct BatchOptions {
  std::optional<std::string> out_dir;  // nothing written when empty (`check` without --out)
  int jobs = 0;                        // worker threads; 0 = all hardware threads
  bool resume = false;                 // skip runs with complete, not stale outputs (LoadRecordedOutcome)
  bool comparisons = true;             // write DIR/<scenario>/comparison.* (off for shards: `merge` writes them)
  bool live_progress = false;          // terminal bar instead of one line per run
  bool live_frames = false;            // with --render on a terminal: the frames line (progress.h)
  bool render_frames = false;          // --render: video frames as each render: section says (lib/render)
  bool video = false;                  // --video: frames, then video.mp4 where ffmpeg is installed
  // The xstiff binary: with more than one worker, optimal-control runs go to child processes
  // (`xstiff worker`, lib/batch/child_run.h) so Ipopt solves run in parallel. Empty: all in
  // process (library users, tests of the in-process path). Outputs are the same either way.
  std::string worker_executable;
  int shard = 0, shards = 0;           // --shard K/N: the marker DIR/shard.json (shard_marker.h); 0: none
};

struct BatchRow {
  std::string scenario, variant;
  RunStatus status = RunStatus::kNotRun;
  double wall_seconds = 0;
  std::string detail;  // failed expectations, divergence reason or error text
};

struct BatchResult {
  std::vector<BatchRow> rows;                      // in run-list order
  std::vector<std::vector<VariantOutcome>> files;  // per file, the outcomes known (run or resumed)
  double wall_seconds = 0;
  bool interrupted = false;
  std::vector<std::string> notes;                  // `merge`: lines for the console (RunBatch prints its own as it goes)
  int Failed() const;                              // failed, diverged, error or not run
};

BatchResult RunBatch(const std::vector<ScenarioFile>& files, const std::vector<RunRef>& runs, const BatchOptions& options);

// `xstiff merge`: the shards' outputs merged into `out_dir` (output/merge.h), as a batch result
// with one row per run of the files, in run-list order: its status as recorded, or "not run"
// when no shard has complete outputs of it.
BatchResult MergeBatch(const std::vector<ScenarioFile>& files, const std::vector<std::string>& shard_dirs,
                       const std::string& out_dir);

// DIR/summary.json and summary.md: one row per run with status, wall time, detail.
void WriteBatchSummary(const OutputLayout& out, const BatchResult& result);
std::string BatchSummaryTable(const BatchResult& result, size_t slowest);

}  // namespace xstiff
