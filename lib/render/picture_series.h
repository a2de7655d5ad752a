// Picture series, as the paper shows the hold and the throws (Figs. 7, 11, 13: the robot at
// several instants): headless snapshots (the thread's GL context, OSMesa or EGL, as frames are
// drawn) of a run's trajectory at a handful of instants, composed side by side into one strip,
// each snapshot labelled with its time underneath.
//
// Two steps, so the composition can be tested without GL: SnapshotSeries draws the instants,
// ComposeStrip lays them out. Deterministic: the same trajectory gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/render_context.h"
#include "render/render_view.h"
#include "render/state_trajectory.h"

namespace xstiff {

inline constexpr int kSeriesInstants = 6;       // snapshots in a strip: the paper's series show 5-8
inline constexpr int kSeriesShotWidth = 400;    // pixels of one snapshot
inline constexpr int kSeriesShotHeight = 400;
inline constexpr int kSeriesGap = 4;            // white pixels between two snapshots
// s: the series spans the first seconds of a run (all of it when shorter): the throws (about
// 1 s), the hold's release, swing and grip at 1 s. Not the whole of a 10 s run: its instants
// 2 s apart would fall on the same phase of a 2 s period and show one picture six times.
inline constexpr double kSeriesSpan = 3.0;

// The paper's figures that are picture series: 7 (the hold), 11 and 13 (the throws). A
// scenario that lists one in `report: figures:` gets its strip.
inline bool IsPictureSeriesFigure(int figure) { return figure == 7 || figure == 11 || figure == 13; }

// n instants evenly spaced from t0 to t1, both ends included (n = 1: t0).
std::vector<double> SeriesTimes(double t0, double t1, int n);

// "t = 0.40 s": the label under a snapshot (two decimals: the series span seconds).
std::string SeriesLabel(double t);

// The labels' text height in pixels under shots `shot_height` tall: half as large again as a
// frame's caption (frame_overlay.h FrameTextPx), read at a strip's reduced display size.
int SeriesLabelPx(int shot_height);

// The snapshots side by side, kSeriesGap white pixels apart, on a white band under them with
// each label centred under its snapshot (FreeType text, frame_font.h), the band 2·SeriesLabelPx
// tall. All shots the same size.
Image ComposeStrip(const std::vector<Image>& shots, const std::vector<std::string>& labels);

// The scene of `traj` seen as `options` say (camera, trace, force arrow; the panels and the
// caption are left out: the strip labels its instants) at each time, kSeriesShotWidth x
// kSeriesShotHeight with 4x multisampling. Throws RunError for a context that draws nothing.
std::vector<Image> SnapshotSeries(const mjModel* m, const StateTrajectory& traj, ViewOptions options,
                                  const std::vector<double>& times);

// SnapshotSeries composed by ComposeStrip with SeriesLabel labels.
Image PictureSeries(const mjModel* m, const StateTrajectory& traj, const ViewOptions& options,
                    const std::vector<double>& times);

}  // namespace xstiff
