// The one tick rule of every figure xstiff draws (issue 28): the smallest 1-2-5 step whose
// ticks over the range number at most `max_ticks`, searched upwards from range / max_ticks.
// Two axes are built on it:
//   TickAxis (NiceTicks): a PLplot paper figure's axis, the data range padded by 4 % and the
//     multiples of the step inside it, labelled with the fewest digits that tell them apart.
//     A range far from 1 (|tick| < 1e-3 or ≥ 1e5) is labelled in units of 10^exponent, which
//     the axis label then states.
//   Axis (NiceAxis): an mjvFigure panel's axis (render/mjv_figure.h), whose grid lines are
//     spread evenly from end to end, so the range is rounded out to multiples of the step.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace xstiff {

// A value a figure can draw: finite and within float range with room to spare (mjvFigure holds
// floats; a diverged run keeps its last rows, which may be NaN, Inf or 1e300). Everything
// else is left out of curves and axis ranges.
constexpr double kMaxPlotMagnitude = 1e12;
inline bool Plottable(double v) { return v >= -kMaxPlotMagnitude && v <= kMaxPlotMagnitude; }  // false for NaN

// Which ticks count against max_ticks: the multiples of the step inside [lo, hi], or those
// from lo rounded down to hi rounded up (the ends are ticks).
enum class TickSpan { kInside, kRoundedOut };

// The rule: the smallest 1-2-5 step ≥ max((hi − lo) / max_ticks, min_step) leaving at most
// max_ticks ticks over [lo, hi] (lo < hi, both finite).
double NiceStep(double lo, double hi, int max_ticks, TickSpan span, double min_step = 0);

// The next 1-2-5 step above `step` (0.2 -> 0.5, 0.5 -> 1).
double NextNiceStep(double step);

struct TickAxis {
  double lo = 0, hi = 1;            // the drawn range: the data range padded by 4 %
  double step = 0.2;                // between ticks, a 1-2-5 number
  std::vector<double> values;       // k·step inside [lo, hi]
  std::vector<std::string> labels;  // one per value, already divided by 10^exponent
  int exponent = 0;                 // labels are in units of 10^exponent (0: none)
};

// The one label rule of every axis xstiff draws (the PLplot figures and the video frames'
// panels alike): the ticks `values` (multiples of `step`) written with the fewest decimals
// that keep every label distinct and within step/100 of its value, in units of
// 10^exponent when the largest |tick| is below 10⁻³ or from 10⁵ up (exponent =
// floor(log10 of it); 0 otherwise). How 10^exponent is written is the medium's: " (×10^k)" in
// a PLplot label (ExponentSuffix), "×10ᵏ" in a frame's unit.
struct TickLabels {
  std::vector<std::string> labels;  // one per value, already divided by 10^exponent
  int exponent = 0;
};
TickLabels LabelTicks(const std::vector<double>& values, double step);

// The one spacing rule of tick labels: neighbouring labels keep half a text height apart.
// `centres` (rising) and `extents` (each label's size along the axis: its width on x, one
// text height on y) are in the same unit as `text_height`.
bool LabelsClear(const std::vector<double>& centres, const std::vector<double>& extents, double text_height);

// At most `max_ticks` ticks over [lo, hi] (a degenerate range is widened; a non-finite one
// becomes [-1, 1]). `min_step` > 0 forces steps at least that large (the caller's way to
// thin labels that would overlap).
TickAxis NiceTicks(double lo, double hi, int max_ticks = 6, double min_step = 0);

// " (×10^k)" in PLplot text (#u … #d: superscript) for an axis label suffix, empty for k = 0.
std::string ExponentSuffix(int exponent);

// An axis with `ticks` grid lines from lo to hi, at multiples of a 1-2-5 step.
struct Axis {
  double lo = 0;
  double hi = 1;
  int ticks = 2;
  int decimals = 1;  // digits after the point that tell two ticks apart
};

// The smallest 1-2-5 axis holding [lo, hi] with at most max_ticks grid lines; a degenerate
// range (a joint at rest) is widened so it still draws, an end that is not Plottable (NaN,
// Inf, huge) makes it [-1, 1].
Axis NiceAxis(double lo, double hi, int max_ticks = 6);

// NiceAxis over the Plottable values among v[0], v[stride], ... (n values).
Axis AxisOf(const double* v, size_t n, size_t stride, int max_ticks = 6);

}  // namespace xstiff
