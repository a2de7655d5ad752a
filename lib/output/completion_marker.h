// A run's completion marker, DIR/<scenario>/<run>/complete.json: written after every other file
// of the run (timeseries.csv, scenario.yaml, metrics.json, the figures, frames/, video.mp4,
// starts/), it names each of them with its size and hash:
//   {"files": [{"path": "ee_path.png", "bytes": 51234, "fnv1a64": "9f0c..."}, ...]}
// (paths from the run's folder, sorted; FNV-1a 64 as scenario.h HashHex). A run is complete
// only if its marker is there and every file it names is a regular file (not a link) with
// those bytes: `--resume`, `merge` and `report` redo a run whose files are missing, short,
// edited or mixed with another run's, instead of trusting them (issue 26).
#pragma once

#include <string>

#include "output/output_layout.h"

namespace xstiff {

// Writes the marker over every regular file now in the folder (the marker itself and
// temporaries of interrupted writes left out). RunError if a file cannot be read back.
void WriteCompletionMarker(const VariantFolder& folder);

// Removes the folder's marker, if any (before a run's files are rewritten).
void RemoveCompletionMarker(const VariantFolder& folder);

// Whether the marker is there, readable, names metrics.json, and every file it names holds
// exactly the bytes it records. Never throws: anything else is "not complete".
bool CompletionMarkerHolds(const VariantFolder& folder);

}  // namespace xstiff
