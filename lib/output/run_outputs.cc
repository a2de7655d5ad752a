#include "output/run_outputs.h"

#include "output/completion_marker.h"
#include "output/part_files.h"
#include "output/variant_outputs.h"

namespace xstiff {

WrittenRun RunWriteDraw(const Scenario& s, const RunOutputs& where) {
  const std::optional<VariantFolder>& parts_folder = where.folder ? where.folder : where.parts;
  // no marker while the run's files are rewritten: a run stopped half way is not complete
  if (where.folder) RemoveCompletionMarker(*where.folder);
  PartStore parts;
  if (parts_folder && KindOf(s).PartCount(s) > 0) {
    if (!where.reuse_parts) RemovePartFiles(*parts_folder, s);  // every part solved again, and kept
    parts = PartFileStore(*parts_folder, s, where.reuse_parts);
  }
  WrittenRun written{RunVariant(s, parts), {}};
  if (where.folder) {
    WriteVariantOutputs(*where.folder, written.outcome);
    if (where.figures) written.keep = WriteRunRenders(*where.folder, written.outcome, where.render);
    WriteCompletionMarker(*where.folder);  // last: it names every file above with its hash
  }
  written.outcome.run.recording = Recording();  // memory stays flat over a batch
  return written;
}

}  // namespace xstiff
