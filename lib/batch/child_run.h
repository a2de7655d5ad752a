// One run of a batch in its own process: `xstiff worker FILE --variant V --out DIR` (the same
// RunVariant, outputs and figures as a worker thread), for runs that solve an optimal control
// problem. Debian's Ipopt/MUMPS is not thread-safe, so in-process solves are serialised
// (lib/ocp/solve_throw.cc); in processes they run side by side and `--jobs 2` pays off.
// A crash inside the solver then also costs one run, not the batch.
#pragma once

#include <string>
#include <vector>

#include "output/run_renders.h"
#include "output/variant_outputs.h"

namespace xstiff {

// The parts `parts` of scenario `s`'s run (run_kinds.h RunParts), in order, in one child
// process of `executable` (`xstiff worker FILE --variant V --out VARIANT_DIR --start K...`),
// which writes each part's file (output/part_files.h, starts/start_K.json) and nothing else.
// Throws RunError as RunInChildProcess does, and when the child left a part's file missing.
void SolvePartsInChildProcess(const std::string& executable, const Scenario& s, const std::string& variant_dir,
                              const std::vector<int>& parts);

// Runs scenario `s` (loaded from s.source_file) in a child process of `executable`, which
// writes DIR's outputs (figures when `figures`), and returns the outcome read back from them
// (metrics, expectations, status; no recording). With `variant_dir` empty the outputs go to a
// temporary folder that is removed. With `reuse_starts` (a resumed batch) the child takes the
// solved parts already in DIR (output/part_files.h). Throws RunError when the child
// fails, is killed, or its outputs are not those of the same resolved scenario and inputs.
VariantOutcome RunInChildProcess(const std::string& executable, const Scenario& s, const std::string& variant_dir,
                                 bool figures, const RenderRequest& request, bool reuse_starts = false);

// The running program's own path (/proc/self/exe), for BatchOptions::worker_executable.
std::string SelfExecutable();

}  // namespace xstiff
