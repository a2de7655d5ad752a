// The list of runs a batch executes: every variant of every scenario file, in a fixed order
// (files as given, directories expanded to their *.yaml sorted by name, variants in file order),
// so shards and resumes are deterministic.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace xstiff {

struct RunRef {
  size_t file = 0;     // index into the loaded files
  size_t variant = 0;  // index into that file's variants
  int part = -1;       // ≥ 0: only this part of the run (a shard's share; `merge` finishes the run)
};

// Files and directories → scenario file paths (InputError for a path that does not exist or a
// directory without scenarios).
std::vector<std::string> ExpandScenarioPaths(const std::vector<std::string>& paths);

// The files the paths name (ExpandScenarioPaths), each loaded; with `only_variant`, only the
// runs of that variant (a sweep: all its points). InputError for two files of one scenario
// name (their outputs would overwrite each other) or a variant no file has.
std::vector<ScenarioFile> LoadScenarioFiles(const std::vector<std::string>& paths, const std::string& only_variant);

std::vector<RunRef> AllRuns(const std::vector<ScenarioFile>& files);

// What a batch is sharded by: every run, in run-list order, with a run made of several parts
// (run_kinds.h RunParts: a multistart throw's starts) as one unit per part, so that its parts
// spread over the shards as they spread over the jobs.
std::vector<RunRef> ShardUnits(const std::vector<ScenarioFile>& files);

// The k-th (1-based) of n deterministic slices of the units: units i with i % n == k − 1. A
// run whose parts all fall in the slice is given back whole, where its first part was.
std::vector<RunRef> Shard(const std::vector<RunRef>& units, int k, int n);

// "K/N" → {K, N}; InputError naming --shard unless it is two decimal integers with
// 1 ≤ K ≤ N ≤ kMaxShards (no sign, space, empty text or trailing characters).
inline constexpr int kMaxShards = 1000000;
std::pair<int, int> ParseShard(const std::string& text);

}  // namespace xstiff
