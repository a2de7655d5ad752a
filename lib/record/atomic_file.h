// Outputs are written to a temporary name in the same folder, flushed, then renamed, so an
// interrupted or failed run never leaves a half-written file under the final name.
#pragma once

#include <string>

namespace xstiff {

// Creates missing parent folders. Throws RunError naming the path and the system's reason.
void WriteFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace xstiff
