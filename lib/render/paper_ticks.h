// Tick values and labels of a paper figure's axis: nice numbers (1-2-5 steps), at most six,
// labelled with the fewest digits that tell them apart. A range far from 1 (|tick| < 1e-3 or
// ≥ 1e5) is labelled in units of 10^exponent, which the axis label then states.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

struct TickAxis {
  double lo = 0, hi = 1;            // the drawn range: the data range padded by 4 %
  double step = 0.2;                // between ticks, a 1-2-5 number
  std::vector<double> values;       // k·step inside [lo, hi]
  std::vector<std::string> labels;  // one per value, already divided by 10^exponent
  int exponent = 0;                 // labels are in units of 10^exponent (0: none)
};

// At most `max_ticks` ticks over [lo, hi] (a degenerate range is widened; a non-finite one
// becomes [-1, 1]). `min_step` > 0 forces steps at least that large (the caller's way to
// thin labels that would overlap).
TickAxis NiceTicks(double lo, double hi, int max_ticks = 6, double min_step = 0);

// The next 1-2-5 step above `step` (0.2 -> 0.5, 0.5 -> 1).
double NextNiceStep(double step);

// " (×10^k)" in PLplot text (#u … #d: superscript) for an axis label suffix, empty for k = 0.
std::string ExponentSuffix(int exponent);

}  // namespace xstiff
