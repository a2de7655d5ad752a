#include "output/merge.h"

#include <filesystem>

#include "common/errors.h"

#include "output/comparison.h"
#include "output/run_renders.h"
#include "output/part_files.h"
#include "output/run_outputs.h"
#include "output/sweep_plots.h"
#include "output/variant_outputs.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// The first shard's complete outputs of `s`, copied over those in `target` (none are copied
// when that shard folder is the target itself).
void CopyFromFirstShard(const std::vector<std::string>& shard_dirs, const Scenario& s, const VariantFolder& target) {
  for (const std::string& shard : shard_dirs) {
    const VariantFolder source = OutputLayout(shard).VariantDir(s);
    std::error_code ec;
    if (fs::equivalent(source.dir(), target.dir(), ec) || !LoadRecordedOutcome(source, s)) continue;
    // both trees were checked link-free (batch_runner.cc MergeBatch: output/no_links.h); a
    // failure is named, never a raw filesystem exception
    fs::create_directories(target.dir(), ec);
    if (!ec) fs::copy(source.dir(), target.dir(), fs::copy_options::overwrite_existing | fs::copy_options::recursive, ec);
    if (ec) throw RunError("merge: cannot copy " + source.dir() + " to " + target.dir() + ": " + ec.message());
    return;
  }
}

// Each part of `s` from the first shard with a valid file of it, into `target`; true when
// `target` then has every part.
bool GatherParts(const std::vector<std::string>& shard_dirs, const Scenario& s, const VariantFolder& target) {
  // one store per folder: each computes the run's provenance hashes once, not per part
  const PartStore in_target = PartFileStore(target, s, true);
  std::vector<std::pair<VariantFolder, PartStore>> in_shards;
  for (const std::string& shard : shard_dirs) {
    const VariantFolder source = OutputLayout(shard).VariantDir(s);
    in_shards.emplace_back(source, PartFileStore(source, s, true));
  }
  bool all = true;
  for (int k = 0; k < KindOf(s).PartCount(s); ++k) {
    if (in_target.load(k)) continue;
    bool found = false;
    for (const auto& [source, store] : in_shards) {
      if (!store.load(k)) continue;
      std::error_code ec;
      fs::create_directories(PartFolder(target, s), ec);
      if (!ec) fs::copy_file(PartFile(source, s, k), PartFile(target, s, k), fs::copy_options::overwrite_existing, ec);
      if (ec) throw RunError("merge: cannot copy " + PartFile(source, s, k) + " to " + PartFile(target, s, k) + ": " + ec.message());
      found = true;
      break;
    }
    all = all && found;
  }
  return all;
}

// The run of `s` given every part from `target`'s files, written there as a batch writes it.
void FinishFromParts(const Scenario& s, const VariantFolder& target) {
  RunOutputs where;
  where.folder = target;
  where.reuse_parts = true;
  RunWriteDraw(s, where);
  ReleaseThreadRenderers();
}

}  // namespace

MergedOutputs MergeShardOutputs(const OutputLayout& out, const std::vector<std::string>& shard_dirs,
                                const std::vector<ScenarioFile>& files) {
  MergedOutputs merged;
  merged.outcomes.resize(files.size());
  for (size_t f = 0; f < files.size(); ++f) {
    std::vector<VariantOutcome> known;  // the comparison's: variants with outputs, file order
    for (const Scenario& s : files[f].variants) {
      const VariantFolder target = out.VariantDir(s);
      CopyFromFirstShard(shard_dirs, s, target);
      if (KindOf(s).PartCount(s) > 1 && !LoadRecordedOutcome(target, s) && GatherParts(shard_dirs, s, target)) {
        FinishFromParts(s, target);
      }
      merged.outcomes[f].push_back(LoadRecordedOutcome(target, s));
      if (merged.outcomes[f].back()) known.push_back(*merged.outcomes[f].back());
    }
    if (known.empty()) continue;
    WriteComparison(out.ScenarioDir(files[f].name), files[f], known);
    const std::vector<std::string> plotted = WriteSweepPlots(out.ScenarioDir(files[f].name), files[f], known);
    merged.notes.insert(merged.notes.end(), plotted.begin(), plotted.end());
  }
  const std::vector<std::string> drawn = WriteScenarioRendersFromOutputs(out, files, 0);  // phase_compare.png, as a single batch draws it
  merged.notes.insert(merged.notes.end(), drawn.begin(), drawn.end());
  return merged;
}

}  // namespace xstiff
