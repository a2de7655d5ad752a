// xstiff worker FILE --variant NAME --out VARIANT_DIR [--no-figures] [--render] [--video]
// [--reuse-starts]:
// internal, started by `batch` (lib/batch/child_run.h): one run with the outputs and figures a
// batch worker thread writes for it, into VARIANT_DIR. The status is in metrics.json; the exit
// code is non-zero only when the run could not be done.
// With --start S...: only those starts of the run's solver, in order, each into
// VARIANT_DIR/starts/start_S.json (output/start_files.h); the batch finishes the run once all
// its starts are there.
#include "common/cancellation.h"
#include "signal_handlers.h"
#include "commands.h"
#include "path_checks.h"
#include "common/errors.h"
#include "output/run_renders.h"
#include "output/start_files.h"
#include "run/run_kinds.h"
#include "output/variant_outputs.h"

namespace xstiff::cli {

Command AddWorker(CLI::App& app) {
  auto* cmd = app.add_subcommand("worker", "internal: one run of a batch in its own process");
  cmd->group("");  // not listed in --help: users call `batch`
  struct Options {
    std::string file, variant, out;
    bool no_figures = false, render = false, video = false, reuse_starts = false;
    std::vector<int> starts;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("file", o->file, "scenario YAML file")->required();
  cmd->add_option("--variant", o->variant, "the run's variant name")->required();
  cmd->add_option("--out", o->out, "the run's output folder")->required()->check(kOutputFolder);
  cmd->add_flag("--no-figures", o->no_figures, "write no still figures");
  cmd->add_flag("--render", o->render, "video frames");
  cmd->add_flag("--video", o->video, "frames and video.mp4");
  cmd->add_flag("--reuse-starts", o->reuse_starts, "take the solved starts already in OUT/starts/ (a resumed batch)");
  cmd->add_option("--start", o->starts, "solve only these starts of the run's multistart")->check(CLI::NonNegativeNumber);
  return [o] {
    InstallInterruptHandlers();  // as a worker thread: the run in flight finishes
    const ScenarioFile file = LoadScenarioFiles({o->file}, "").front();
    for (const Scenario& s : file.variants) {
      if (s.variant != o->variant) continue;
      const VariantFolder folder(o->out);
      if (!o->starts.empty()) {
        if (!KindOf(s).solve_start) throw InputError(o->file + ": variant '" + o->variant + "' is not made of solver starts");
        for (int start : o->starts) WriteStartFile(folder, s, start, KindOf(s).solve_start(s, start));
        return 0;
      }
      if (!o->reuse_starts) RemoveStartFiles(folder);  // every start solved again, and kept
      VariantOutcome outcome = RunVariant(s, RunInputs{StartFileStore(folder, s, o->reuse_starts)});
      WriteVariantOutputs(folder, outcome);
      if (!o->no_figures) WriteRunRenders(folder, outcome, RenderRequest{o->render || o->video, o->video});
      ReleaseThreadRenderers();
      return 0;
    }
    throw InputError(o->file + ": no variant named '" + o->variant + "'");
  };
}

}  // namespace xstiff::cli
