// xstiff view FILE [--variant V] [--record DIR] [--script FILE]: the scenario live in a window,
// the mouse as the human's hand (lib/viewer, docs/viewer.md). No display: exit 2 with a pointer
// to `run --render`.
#include <cstdio>
#include <iostream>

#include <optional>

#include "batch/output_lock.h"
#include "commands.h"
#include "common/errors.h"
#include "path_checks.h"
#include "viewer/input_script.h"
#include "viewer/viewer_session.h"
#include "viewer/viewer_window.h"

namespace xstiff::cli {

Command AddView(CLI::App& app) {
  auto* cmd = app.add_subcommand("view", "run a virtual-coupling scenario live in a window and push the robot with the mouse");
  auto file = std::make_shared<std::string>();
  auto variant = std::make_shared<std::string>();
  auto record = std::make_shared<std::string>();
  auto script = std::make_shared<std::string>();
  cmd->add_option("file", *file, "scenario YAML file (virtual: the Panda)")->required();
  cmd->add_option("--variant", *variant, "the variant to start with (default: the first); v switches");
  cmd->add_option("--record", *record, "write each trial here as `run` does, with its replayable hand.csv")
      ->check(kOutputFolder);
  cmd->add_option("--script", *script, "timed input events instead of (or besides) a person: tests, demos");
  return [=] {
    const std::vector<ScenarioFile> files = LoadScenarioFiles({*file}, "");
    const std::vector<Scenario>& variants = files.at(0).variants;
    size_t start = 0;
    if (!variant->empty()) {
      start = variants.size();
      for (size_t i = 0; i < variants.size() && start == variants.size(); ++i) {
        if (variants[i].variant == *variant) start = i;
      }
      if (start == variants.size()) throw InputError(*file + ": no variant named '" + *variant + "'");
    }
    ViewerWindowOptions options;
    if (!script->empty()) options.script = ReadInputScript(*script);
    // trials are written into --record as `run` writes: one writer at a time (docs/batch.md)
    std::optional<OutputLock> lock;
    if (!record->empty()) lock.emplace(*record);
    ViewerSession session(variants, start, *record);  // refuses other run kinds (exit 2)
    if (const std::string problem = DisplayProblem(); !problem.empty()) {
      std::cerr << "error: xstiff view needs a display: " << problem << ".\n"
                << "  Without one, run the scenario headless and get its frames with live phase panels:\n"
                << "    xstiff run " << *file << " --render\n";
      return 2;
    }
    const ViewerStats stats = RunViewerWindow(session, options);
    // drawing and stepping measured apart: which of the two a slow machine ran out of
    std::fprintf(stderr, "view: %ld frames in %.1f s (%.1f ms drawing each, %ld skipped for the physics), %.2f s simulated "
                 "(%.3f s of stepping a simulated s): real-time factor %.2f, behind in %ld frames\n",
                 stats.frames, stats.wall_seconds, stats.frames ? 1e3 * stats.draw_seconds / stats.frames : 0.0,
                 stats.skipped_frames, stats.simulated_seconds, stats.physics_cost, stats.real_time_factor(),
                 stats.behind_frames);
    for (const std::string& dir : session.written()) {
      std::cout << "trial written: " << dir << "/  (replay: xstiff run " << dir << "/scenario.yaml)\n";
    }
    for (const std::string& why : session.not_written()) std::cerr << "trial not written: " << why << "\n";
    return session.not_written().empty() ? 0 : 1;
  };
}

}  // namespace xstiff::cli
