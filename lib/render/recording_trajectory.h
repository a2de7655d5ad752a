// From a run's Recording to what the renderer draws: the q:<joint> and qd:<joint> columns
// become a StateTrajectory of the scenario's model. The renderer itself never sees a Recording
// (a run's own pictures read it through figures/run_pictures.h).
#pragma once

#include <mujoco/mujoco.h>

#include <cstddef>
#include <string>
#include <vector>

#include "record/recording.h"
#include "render/state_trajectory.h"

namespace xstiff {

// qpos from q:<joint>, qvel from qd:<joint> for every scalar joint of m (model order), one
// sample per recording row, time from `time`. Throws InputError if a joint's columns are
// missing (a recording of another model).
StateTrajectory TrajectoryFromRecording(const mjModel* m, const Recording& rec);

// Reads back a CSV written by record/csv_writer (header row, shortest round-trip numbers, so
// the doubles are exactly the recorded ones). Throws RunError naming the file for a bad row,
// InputError for a path that is not a regular file of at most 1 GiB (common/input_file.h).
Recording ReadRecordingCsv(const std::string& path);

// At most max_samples samples, evenly spaced by index, first and last kept; deterministic,
// so what is drawn from it does not depend on when or where it was made.
StateTrajectory Decimate(const StateTrajectory& traj, size_t max_samples);

}  // namespace xstiff
