// The names a scenario gives that become output folders: the scenario's `name:` (DIR/<name>/),
// its variants' names and sweep labels (DIR/<name>/<run>/). Besides the character set the
// loader checks, a name must fit a file system and must not be taken by a file xstiff itself
// writes beside it (output/output_layout.h lists every one; tests/unit/output/
// reserved_names_test.cc checks that this list holds them all).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace xstiff {

// bytes: a path component is at most 255 bytes (NAME_MAX), and xstiff adds suffixes to the
// names of the files it writes there (".tmp.<pid>.<n>" while writing)
inline constexpr std::size_t kMaxFolderNameBytes = 200;

// Every file and folder name xstiff writes in an output folder, at any level (DIR, a scenario's
// folder, a run's folder): summary.json, comparison.md, metrics.json, frames, ...
const std::vector<std::string>& ReservedOutputNames();

// Why `name` cannot name an output folder although its characters are allowed: too long, or
// one of ReservedOutputNames() or a pattern of them (sweep_<metric>.png, figNN_MM.svg|pdf|png),
// compared ignoring case (a case-insensitive file system takes Comparison.md for comparison.md).
// Empty if it can.
std::string FolderNameProblem(const std::string& name);

}  // namespace xstiff
