// The pictures of a run, written next to its CSV and metrics (docs/rendering.md):
//   DIR/<scenario>/<variant>/phase_portrait.png, ee_path.png, timeseries.png   every run
//   DIR/<scenario>/<variant>/frames/frame_00000.png …, video.mp4     --render / --video
//   DIR/<scenario>/phase_compare.png                                   after all runs
//   DIR/<scenario>/figNN_series_<variant>.png                          after all runs: Figs. 7, 11, 13
//   DIR/<scenario>/figNN_overlay_<variant>.png                         the same instants overlaid
//   DIR/<scenario>/compare/frames/…, compare/video.mp4      layout: compare with --render
//
// The three pictures of every run are composed by figures/run_pictures.h and drawn by the plot
// leaf (PLplot, no GL); frames and picture series use the thread's GL context (thread_local),
// kept for all its runs and destroyed when the thread ends, before the process exits. A run hands back
// what the scenario-level pictures need (RenderKeep), so its recording can be dropped.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "output/variant_outputs.h"
#include "render/state_trajectory.h"
#include "scenario/scenario.h"

namespace xstiff {

// Frames drawn so far of a sequence (`what`: "<scenario>/<variant>" or "<scenario>/compare"),
// after each frame; called from the drawing threads. The console's live line (batch/progress.h).
using FrameProgress = std::function<void(const std::string& what, size_t done, size_t total)>;

struct RenderRequest {
  bool frames = false;  // --render: video frames as the scenario's render: section says
  bool video = false;   // --video: frames, then video.mp4 through ffmpeg where installed
  FrameProgress progress;  // empty: nothing told (no TTY, a worker process, tests)
};

constexpr size_t kKeptSamples = 4000;  // per variant for phase_compare.png

// What a finished run leaves for the pictures drawn after all runs.
struct RenderKeep {
  bool valid = false;
  std::string source_file, scenario, variant;
  StateTrajectory phase;  // decimated to kKeptSamples: phase_compare.png
  StateTrajectory full;   // whole run, only for a variant of a compare layout with --render
  std::vector<double> force;  // (T x 3) N, f_ext at each sample of `full`; empty: none recorded
  std::vector<std::string> notes;  // for the console (a video ffmpeg could not make); the library prints nothing
};

// Writes the run's three pictures (always) and frames (request.frames, layout single), and
// returns what WriteScenarioRenders needs. Throws InputError/RunError with a how-to-fix
// message for a model with nothing to see (render/visibility.h), a broken GL context, a frame
// too large for it or an unwritable folder; the run's metrics.json then says status "error",
// with that message as its reason (a failed render is a failed run, never "ok").
RenderKeep WriteRunRenders(const VariantFolder& folder, const VariantOutcome& outcome,
                           const RenderRequest& request);

// phase_compare.png for every file, and the compare layout's frames; `jobs` threads, each
// with its own GL context. A variant without a RenderKeep (resumed, another shard's) is read
// back from its CSV in `out`; a file with a variant in neither place is skipped. The threads
// are those of common/work_pool.h. Throws the error of the first failed picture (file order),
// or RunError when a signal stopped the drawing. Returns notes for the console (a figure whose
// labels crowd, a video not made).
std::vector<std::string> WriteScenarioRenders(const OutputLayout& out, const std::vector<ScenarioFile>& files,
                                              const std::vector<RenderKeep>& kept, const RenderRequest& request,
                                              int jobs);

// After `merge`: phase_compare.png from the variants' CSVs alone, the same bytes a single
// batch draws from memory.
std::vector<std::string> WriteScenarioRendersFromOutputs(const OutputLayout& out, const std::vector<ScenarioFile>& files,
                                                         int jobs);

// Drops the calling thread's GL context now (it otherwise goes when the thread ends).
void ReleaseThreadRenderers();

}  // namespace xstiff
