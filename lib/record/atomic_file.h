// Outputs are written to a temporary name in the same folder, flushed (fsync), renamed, and the
// folder flushed (fsync) too, so an interrupted or failed run never leaves a half-written file
// under the final name, and a finished file survives a power loss.
#pragma once

#include <string>

namespace xstiff {

// Creates missing parent folders. On any failure (open, write, fsync, close, rename: a full
// disk, a read-only folder, a file-size limit) the temporary file is removed, the final name
// keeps what it held before (nothing or a complete earlier file), and RunError names the path
// and the system's reason, e.g. "cannot write DIR/timeseries.csv: No space left on device".
void WriteFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace xstiff
