// DIR/shard.json, written by `batch --shard K/N` before its first run: which slice of the run
// list the folder holds. `merge` reads the markers of its --shards folders to name the shard
// a missing run belongs to (run i is in shard i mod N + 1, run_list.h), so a killed array task
// is reported as "shard 2/3", the one to rerun with --resume.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch/run_list.h"
#include "output/output_layout.h"

namespace xstiff {

struct ShardMarker {
  int k = 0, n = 0;    // shard K of N
  std::string folder;  // where it was found
};

void WriteShardMarker(const OutputLayout& out, int k, int n);

// the markers found in `folders` (absent, unreadable or malformed ones are skipped: a shard
// killed before it wrote one is as missing as one never started)
std::vector<ShardMarker> ReadShardMarkers(const std::vector<std::string>& folders);

// why run `index` of the list has no outputs, naming its shard when the markers say which
std::string MissingRunDetail(const std::vector<ShardMarker>& markers, size_t index);

}  // namespace xstiff
