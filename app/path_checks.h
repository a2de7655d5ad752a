// Validators for the paths a command line names as outputs or as folders to read, checked
// before anything runs (CLI11 then exits 2 with "--out: ..."). A run-time failure (a read-only
// parent, a full disk) is still reported by the write that meets it.
#pragma once

#include <CLI/CLI.hpp>

namespace xstiff::cli {

// --out DIR: a folder, or a path where one can be made. Refused: an empty path (it would be
// the working folder), an existing file, device, FIFO or socket, and a symlink to nothing.
// Also refused: a path over 3400 bytes or with a component over 255 (the runs' folders and
// files go below it, within the system's 4096-byte limit).
extern const CLI::Validator kOutputFolder;

// `worker --out`: a run's folder, made by the batch below its --out: the checks of
// kOutputFolder but the length (its --out was checked).
extern const CLI::Validator kRunFolder;

// An output file (adapt OUT): absent or a regular file. A device, FIFO, socket or folder under
// that name is refused: the atomic write's rename would replace it (as root, even /dev/full).
extern const CLI::Validator kOutputFile;

// A folder to read (report DIR, merge --shards): it exists and is a folder.
extern const CLI::Validator kExistingFolder;

}  // namespace xstiff::cli
