// The faded overlay of a picture series (Figs. 7, 11, 13: the paper shows the robot at several
// instants in one picture, earlier instants fainter): the snapshots of one fixed camera
// (render/picture_series.h SnapshotSeries) drawn over each other in time order.
//
// The scene behind the robot is the per-pixel median of the shots (the robot covers a pixel in
// few of them). Where a shot differs from that scene it is blended in with an opacity rising
// linearly from kOverlayFirstOpacity (the first instant) to 1 (the last), so a later instant
// lies over an earlier one and the last is drawn as it is. Integer arithmetic: the same shots
// give the same bytes.
#pragma once

#include <string>
#include <vector>

#include "render/image.h"

namespace xstiff {

inline constexpr int kOverlayFirstOpacity = 64;  // of 256: the first instant's opacity
inline constexpr int kOverlayThreshold = 24;     // summed |Δ| of R, G, B: a pixel the shot changes

// The shots (all the same size, in time order) overlaid on their median scene, over a white
// band 2·SeriesLabelPx tall with `label` centred in it (FreeType text, frame_font.h; smaller
// where it would not fit the width).
Image ComposeOverlay(const std::vector<Image>& shots, const std::string& label);

// "t = 0.00 to 1.00 s, earlier fainter": the overlay's label.
std::string OverlayLabel(double t0, double t1);

}  // namespace xstiff
