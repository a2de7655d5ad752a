// xstiff run FILE... [--out DIR] [--variant NAME] [--jobs N]: simulate and write CSV, metrics,
// comparisons. xstiff check FILE...: the same, exit 0 only if every expectation holds.
#include <iostream>
#include <optional>

#include "batch/batch_runner.h"
#include "output/comparison.h"
#include "batch/child_run.h"
#include "batch/output_lock.h"
#include "common/cancellation.h"
#include "signal_handlers.h"
#include "batch/progress.h"
#include "commands.h"
#include "path_checks.h"
#include "common/errors.h"

namespace xstiff::cli {

BatchResult RunAndReport(const std::vector<ScenarioFile>& files, BatchOptions options) {
  options.worker_executable = SelfExecutable();  // Ipopt solves in parallel processes
  // SIGINT/SIGTERM stop the run in flight within a step (common/cancellation.h); the command
  // then exits with 128 + the signal (InterruptedExitCode)
  std::optional<OutputLock> lock;  // one writer per --out: a second exits 2 (docs/batch.md)
  if (options.out_dir) lock.emplace(*options.out_dir);
  InstallInterruptHandlers();
  std::cerr << ModelSettingsNotice(files);  // what of the models' own settings stays on, once
  const BatchResult result = RunBatch(files, AllRuns(files), options);
  if (result.interrupted) {
    std::cerr << "interrupted by signal " << InterruptSignal()
              << ": the run in flight stopped and was not written, no comparison written\n";
  }
  for (size_t f = 0; f < files.size(); ++f) std::cout << ComparisonTable(files[f], result.files[f]);
  std::cout << std::flush;
  return result;
}

Command AddRun(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "simulate scenario files and write timeseries.csv, metrics.json, comparison");
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("renders");
  auto variant = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  cmd->add_option("files", *files, "scenario YAML files or folders")->required();
  cmd->add_option("--out", *out, "output folder (default renders/)")->check(kOutputFolder);
  cmd->add_option("--variant", *variant, "run only this variant (with a sweep: a variant as written runs at every grid point)");
  cmd->add_option("--jobs", *jobs, "worker threads (default: all cores); outputs do not depend on it")
      ->check(kJobsRange);
  auto render = std::make_shared<bool>(false), video = std::make_shared<bool>(false);
  cmd->add_flag("--render", *render, "also write video frames DIR/<scenario>/<variant>/frames/ (render: section)");
  cmd->add_flag("--video", *video, "frames, then video.mp4 with ffmpeg where installed (implies --render)");
  return [=] {
    BatchOptions options;
    options.out_dir = *out;
    options.jobs = *jobs;
    options.render_frames = *render || *video;
    options.video = *video;
    // frames take minutes: a line that counts them on a terminal, nothing in logs and pipes
    options.live_frames = options.render_frames && Progress::TerminalWantsLive();
    const BatchResult result = RunAndReport(LoadScenarioFiles(*files, *variant), options);
    std::cout << "outputs in " << *out << "/\n";
    // `run` reports expectations, `check` gates on them; a run that diverged or errored failed
    int broken = 0;
    for (const BatchRow& r : result.rows) broken += r.status == RunStatus::kDiverged || r.status == RunStatus::kSolverFailed || r.status == RunStatus::kError;
    if (broken > 0) std::cerr << "error: " << broken << " run(s) diverged or failed to run\n";
    if (result.interrupted) return InterruptedExitCode();
    return broken > 0 ? 1 : 0;
  };
}

Command AddCheck(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "run scenario files and exit 0 only if every expectation holds");
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  cmd->add_option("files", *files, "scenario YAML files or folders")->required();
  cmd->add_option("--out", *out, "also write outputs to this folder")->check(kOutputFolder);
  cmd->add_option("--jobs", *jobs, "worker threads (default: all cores)")->check(kJobsRange);
  return [=] {
    BatchOptions options;
    if (!out->empty()) options.out_dir = *out;
    options.jobs = *jobs;
    const BatchResult result = RunAndReport(LoadScenarioFiles(*files, ""), options);
    const int failed = result.Failed();
    std::cout << "check: " << result.rows.size() - failed << " passed, " << failed << " failed\n";
    if (result.interrupted) return InterruptedExitCode();
    return failed == 0 ? 0 : 1;
  };
}

}  // namespace xstiff::cli
