// The replay file of `- replay: {file: F}`, a recorded hand (interaction_spec.h, ReplaySpec): a CSV
//   time,body,point:x,point:y,point:z,f_ext:x,f_ext:y,f_ext:z
// one row per change of the hand, times strictly increasing (s), bodies of the model, point in
// the body's frame (m), force in the world frame (N); `#` starts a comment line. It is read
// through ReadInputFile, and a bad row fails with FILE:LINE:COLUMN and what was expected.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "scenario/interaction_spec.h"

namespace xstiff {

inline constexpr const char* kReplayHeader = "time,body,point:x,point:y,point:z,f_ext:x,f_ext:y,f_ext:z";

// The name a run's folder keeps its index-th replay under (0-based among the replays, in
// interaction order): hand.csv, hand2.csv, … The resolved scenario written beside the run names
// it so (`- replay: {file: hand.csv}`) and output/variant_outputs.cc writes the rows there; a
// resolved scenario's replay files resolve from its own folder, so the folder can be moved.
std::string ReplayFileName(size_t index);

// The rows as a replay file's text (full precision: the file replays bit for bit).
std::string ReplayFileText(const std::vector<ReplayRow>& rows);

// The rows of a replay file's text; InputError located at file:line:column. m: bodies checked if given.
std::vector<ReplayRow> ParseReplayRows(const std::string& text, const std::string& file, const mjModel* m);

}  // namespace xstiff
