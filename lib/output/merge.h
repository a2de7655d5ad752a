// `xstiff merge`: one output folder from the folders of a batch's shards (`batch --shard K/N`),
// the same bytes a single batch writes. A run's complete outputs (LoadRecordedOutcome: same
// resolved scenario and inputs) come from the first shard folder that has them and are copied
// into the merged folder, unless that shard folder is the merged folder itself (a shared file
// system: nothing to copy). A run whose parts the shards solved apart (run_list.h ShardUnits;
// a throw's solver starts) is finished here: each part's file from the first shard with a
// valid one (part_files.h), then the run given all of them (run_outputs.h: for a throw its
// replay, outputs and figures; no Ipopt).
// Then the scenario-level outputs a shard leaves out: comparison.*,
// sweep_<metric>.png and phase_compare.png, drawn from the merged outputs alone.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "output/output_layout.h"
#include "run/variant_outcome.h"
#include "scenario/scenario.h"

namespace xstiff {

// outcomes[f][v]: variant v of files[f] as read back from the merged folder (no recording),
// nullopt when no shard has complete outputs of it.
struct MergedOutputs {
  std::vector<std::vector<std::optional<VariantOutcome>>> outcomes;
  std::vector<std::string> notes;  // for the console; the library prints nothing
};

MergedOutputs MergeShardOutputs(const OutputLayout& out, const std::vector<std::string>& shard_dirs,
                                const std::vector<ScenarioFile>& files);

}  // namespace xstiff
