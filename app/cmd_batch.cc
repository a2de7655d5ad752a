// xstiff batch FILES|DIRS... --out DIR [--jobs N] [--resume] [--shard K/N]: every scenario and
// variant on a thread pool, with a summary. xstiff merge FILES|DIRS... --out DIR --shards D...:
// combines shard outputs into one folder, comparisons and summary.
#include <filesystem>
#include <iostream>

#include "batch/batch_runner.h"
#include "output/comparison.h"
#include "batch/child_run.h"
#include "common/cancellation.h"
#include "signal_handlers.h"
#include "batch/progress.h"
#include "commands.h"
#include "common/errors.h"
#include "output/run_renders.h"
#include "output/sweep_plots.h"

namespace xstiff::cli {
namespace {

namespace fs = std::filesystem;

int Finish(const BatchResult& result, const std::string& out) {
  WriteBatchSummary(OutputLayout(out), result);
  std::cout << BatchSummaryTable(result, 5) << "summary in " << out << "/summary.md\n";
  if (result.interrupted) {
    std::cerr << "interrupted by signal " << InterruptSignal() << ": runs in flight stopped within a step and were not written, the rest not run\n";
  }
  return result.Failed() == 0 && !result.interrupted ? 0 : 1;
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
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("--jobs", o->jobs, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", o->resume, "skip runs whose complete outputs exist for the same resolved scenario");
  cmd->add_option("--shard", o->shard, "run only the K-th of N deterministic slices of the run list (K/N)");
  cmd->add_flag("--render", o->render, "also write video frames DIR/<scenario>/<variant>/frames/ (render: section)");
  cmd->add_flag("--video", o->video, "frames, then video.mp4 with ffmpeg where installed (implies --render)");
  return [o] {
    const std::vector<ScenarioFile> files = LoadScenarioFiles(o->files, "");
    std::vector<RunRef> runs = AllRuns(files);
    BatchOptions options;
    options.out_dir = o->out;
    options.jobs = o->jobs;
    options.resume = o->resume;
    options.render_frames = o->render || o->video;
    options.video = o->video;
    options.live_progress = Progress::TerminalWantsLive();
    options.worker_executable = SelfExecutable();  // Ipopt solves in parallel processes
    if (!o->shard.empty()) {
      const auto [k, n] = ParseShard(o->shard);
      runs = Shard(runs, k, n);
      options.comparisons = false;  // a shard sees part of each comparison; `merge` writes them
    }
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
  cmd->add_option("--shards", *shards, "the shards' output folders (may include --out itself)")->required();
  cmd->add_option("--out", *out, "merged output folder")->required();
  return [=] {
    const std::vector<ScenarioFile> loaded = LoadScenarioFiles(*files, "");
    // each run's complete outputs come from the first shard that has them (none are copied when a
    // shard is --out itself, as on a shared file system); a run no shard has is "not run"
    const std::vector<RunRef> runs = AllRuns(loaded);
    const OutputLayout layout(*out);
    BatchResult result;
    result.rows.resize(runs.size());
    result.files.resize(loaded.size());
    for (size_t i = 0; i < runs.size(); ++i) {
      const Scenario& s = loaded[runs[i].file].variants[runs[i].variant];
      const VariantFolder target = layout.VariantDir(s);
      for (const std::string& shard : *shards) {
        const VariantFolder source = OutputLayout(shard).VariantDir(s);
        std::error_code ec;
        if (fs::equivalent(source.dir(), target.dir(), ec) || !LoadRecordedOutcome(source, s)) continue;
        fs::create_directories(target.dir());
        fs::copy(source.dir(), target.dir(), fs::copy_options::overwrite_existing | fs::copy_options::recursive);
        break;
      }
      result.rows[i] = {s.name, s.variant, RunStatus::kNotRun, 0, "no shard has complete outputs"};
      if (auto recorded = LoadRecordedOutcome(target, s)) {
        result.rows[i].status = recorded->run.solver_failed ? RunStatus::kSolverFailed
                                : recorded->run.diverged ? RunStatus::kDiverged
                                : recorded->passed()   ? RunStatus::kPassed
                                                       : RunStatus::kFailed;
        result.rows[i].detail = "";
        result.files[runs[i].file].push_back(std::move(*recorded));
      }
    }
    for (size_t f = 0; f < loaded.size(); ++f) {
      if (result.files[f].empty()) continue;
      WriteComparison(layout.ScenarioDir(loaded[f].name), loaded[f], result.files[f]);
      WriteSweepPlots(layout.ScenarioDir(loaded[f].name), loaded[f], result.files[f]);
    }
    WriteScenarioRendersFromOutputs(layout, loaded, 0);  // phase_compare.png, as a single batch draws it
    return Finish(result, *out);
  };
}

}  // namespace xstiff::cli
