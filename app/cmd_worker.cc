// xstiff worker FILE --variant NAME --out VARIANT_DIR [--no-figures] [--render] [--video]
// [--reuse-starts]:
// internal, started by `batch` (lib/batch/child_run.h): one run with the outputs and figures a
// batch worker thread writes for it, into VARIANT_DIR. The status is in metrics.json; the exit
// code is non-zero only when the run could not be done.
// With --start K...: only those parts of the run (run/run_kinds.h RunParts: a throw's solver
// starts), in order, each into its file (output/part_files.h, VARIANT_DIR/starts/start_K.json);
// the batch finishes the run once all its parts are there.
#include "common/cancellation.h"
#include "signal_handlers.h"
#include "commands.h"
#include "path_checks.h"
#include "common/errors.h"
#include <iostream>

#include "output/part_files.h"
#include "output/run_outputs.h"
#include "run/run_kinds.h"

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
  cmd->add_option("--out", o->out, "the run's output folder")->required()->check(kRunFolder);
  cmd->add_flag("--no-figures", o->no_figures, "write no still figures");
  cmd->add_flag("--render", o->render, "video frames");
  cmd->add_flag("--video", o->video, "frames and video.mp4");
  cmd->add_flag("--reuse-starts", o->reuse_starts, "take the solved parts already in OUT (starts/: a resumed batch)");
  cmd->add_option("--start", o->starts, "solve only these parts of the run (a throw's multistart starts)")->check(CLI::NonNegativeNumber);
  return [o] {
    InstallInterruptHandlers();  // as a worker thread: the run in flight finishes
    const ScenarioFile file = LoadScenarioFiles({o->file}, "").front();
    for (const Scenario& s : file.variants) {
      if (s.variant != o->variant) continue;
      const VariantFolder folder(o->out);
      const RunKind& kind = KindOf(s);
      if (!o->starts.empty()) {
        if (kind.PartCount(s) == 0) throw InputError(o->file + ": variant '" + o->variant + "' is not made of parts");
        for (int part : o->starts) {
          if (part >= kind.PartCount(s)) {
            throw InputError(o->file + ": variant '" + o->variant + "' has " + std::to_string(kind.PartCount(s)) + " " +
                             kind.parts.name + "s; no " + kind.parts.name + " " + std::to_string(part));
          }
          const SolvedPart solved = kind.parts.solve(s, part);
          if (!solved.note.empty()) std::cerr << solved.note << "\n";
          WritePartFile(folder, s, part, solved.result);
        }
        return 0;
      }
      RunOutputs where;
      where.folder = folder;
      where.figures = !o->no_figures;
      where.render.frames = o->render || o->video;  // no progress line: a worker has no terminal
      where.render.video = o->video;
      where.reuse_parts = o->reuse_starts;
      const WrittenRun written = RunWriteDraw(s, where);
      for (const std::string& note : written.outcome.run.notes) std::cerr << note << "\n";
      for (const std::string& note : written.keep.notes) std::cerr << note << "\n";
      ReleaseThreadRenderers();
      return 0;
    }
    throw InputError(o->file + ": no variant named '" + o->variant + "'");
  };
}

}  // namespace xstiff::cli
