// Run, write, draw: the one routine that makes a run and its outputs, for a batch's worker
// threads, `xstiff worker` and `merge` alike. The run is given its parts from the folder's part
// files where `reuse_parts` (part_files.h) and keeps every part it solves there; its outputs
// (variant_outputs.h) and figures (run_renders.h) are written to the folder.
#pragma once

#include <optional>

#include "output/output_layout.h"
#include "output/run_renders.h"
#include "run/variant_outcome.h"

namespace xstiff {

struct RunOutputs {
  std::optional<VariantFolder> folder;  // none: nothing written (`check` without --out)
  std::optional<VariantFolder> parts;   // where parts are kept when nothing else is written (a scratch folder)
  bool figures = true;                  // the still figures (and frames as `render` says)
  RenderRequest render;
  bool reuse_parts = false;             // the parts already in the folder are given to the run
};

struct WrittenRun {
  VariantOutcome outcome;  // its recording dropped once drawn: the comparison needs metrics only
  RenderKeep keep;         // what the scenario-level pictures need
};

WrittenRun RunWriteDraw(const Scenario& s, const RunOutputs& where);

}  // namespace xstiff
