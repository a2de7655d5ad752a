// xstiff batch FILES|DIRS... --out DIR [--jobs N] [--resume] [--shard K/N]: every scenario and
// variant on a thread pool, with a summary. xstiff merge FILES|DIRS... --out DIR --shards D...:
// combines shard outputs into one folder, comparisons and summary.
#include <iostream>

#include "batch/batch_runner.h"
#include "batch/child_run.h"
#include "batch/output_lock.h"
#include "batch/progress.h"
#include "commands.h"
#include "path_checks.h"
#include "common/cancellation.h"
#include "signal_handlers.h"

namespace xstiff::cli {
namespace {

int Finish(const BatchResult& result, const std::string& out_dir) {
  const OutputLayout out(out_dir);
  for (const std::string& note : result.notes) std::cerr << note << "\n";
  WriteBatchSummary(out, result);
  std::cout << BatchSummaryTable(result, 5) << "summary in " << out.SummaryMd() << "\n";
  if (result.interrupted) {
    std::cerr << "interrupted by signal " << InterruptSignal() << ": runs in flight stopped within a step and were not written, the rest not run\n";
  }
  // a stopped batch exits as the shell convention has it (128 + the signal: 130, 143), like run
  if (result.interrupted) return InterruptedExitCode();
  return result.Failed() == 0 ? 0 : 1;
}

}  // namespace

Command AddBatch(CLI::App& app) {
  auto* cmd = app.add_subcommand("batch", "run every scenario and variant in parallel, with a summary");
  struct Options {
    std::vector<std::string> files;
    std::string out, shard;
    int jobs = 0;
    bool resume = false;
    bool render = false, video = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("files", o->files, "scenario YAML files or folders")->required();
  cmd->add_option("--out", o->out, "output folder")->required()->check(kOutputFolder);
  cmd->add_option("--jobs", o->jobs, "worker threads (default: all cores)")->check(kJobsRange);
  cmd->add_flag("--resume", o->resume, "skip runs whose complete outputs exist for the same resolved scenario, model files and xstiff version");
  CLI::Option* shard = cmd->add_option("--shard", o->shard, "run only the K-th of N deterministic slices of the run list (K/N)");
  cmd->add_flag("--render", o->render, "also write video frames DIR/<scenario>/<variant>/frames/ (render: section)");
  cmd->add_flag("--video", o->video, "frames, then video.mp4 with ffmpeg where installed (implies --render)");
  return [o, shard] {
    if (shard->count() > 0) ParseShard(o->shard);  // `--shard ''` is refused, not "no shard": before any load
    const std::vector<ScenarioFile> files = LoadScenarioFiles(o->files, "");
    std::vector<RunRef> runs = AllRuns(files);  // a shard: ShardUnits below
    BatchOptions options;
    options.out_dir = o->out;
    options.jobs = o->jobs;
    options.resume = o->resume;
    options.render_frames = o->render || o->video;
    options.video = o->video;
    options.live_progress = Progress::TerminalWantsLive();
    options.live_frames = options.render_frames && options.live_progress;  // the frames line (progress.h)
    options.worker_executable = SelfExecutable();  // Ipopt solves in parallel processes
    if (shard->count() > 0) {
      const auto [k, n] = ParseShard(o->shard);
      runs = Shard(ShardUnits(files), k, n);
      options.shard = k;
      options.shards = n;
      options.comparisons = false;  // a shard sees part of each comparison; `merge` writes them
    }
    const OutputLock lock(o->out);  // one writer per --out: a second exits 2 (docs/batch.md)
    InstallInterruptHandlers();
    return Finish(RunBatch(files, runs, options), o->out);
  };
}

Command AddMerge(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "combine shard outputs into one folder with comparisons and summary");
  auto files = std::make_shared<std::vector<std::string>>();
  auto shards = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("files", *files, "the scenario files or folders the shards ran")->required();
  cmd->add_option("--shards", *shards, "the shards' output folders (may include --out itself)")
      ->required()
      ->check(kExistingFolder);
  cmd->add_option("--out", *out, "merged output folder")->required()->check(kOutputFolder);
  return [=] {
    const std::vector<ScenarioFile> loaded = LoadScenarioFiles(*files, "");
    const OutputLock lock(*out);
    return Finish(MergeBatch(loaded, *shards, *out), *out);
  };
}

}  // namespace xstiff::cli
