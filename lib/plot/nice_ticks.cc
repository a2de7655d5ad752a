#include "plot/nice_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace xstiff {
namespace {

// The 1-2-5 number at or above x > 0.
double NiceAtOrAbove(double x) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(x)));
  for (double s : {1.0, 2.0, 5.0, 10.0}) {
    if (s * magnitude >= x * (1 - 1e-9)) return s * magnitude;
  }
  return 10 * magnitude;
}

// How many ticks a step of `step` puts over [lo, hi] (1e-9: a tick on an end counts once).
double TickCount(double lo, double hi, double step, TickSpan span) {
  if (span == TickSpan::kInside) return std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9) + 1;
  return std::ceil(hi / step - 1e-9) - std::floor(lo / step + 1e-9) + 1;
}

std::string Fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  std::string s = buffer;
  if (s == "-0" || (s.rfind("-0.", 0) == 0 && s.find_first_not_of("-0.") == std::string::npos)) s.erase(0, 1);
  return s;
}

}  // namespace

double NextNiceStep(double step) { return NiceAtOrAbove(step * 1.5); }

double NiceStep(double lo, double hi, int max_ticks, TickSpan span, double min_step) {
  // below (hi − lo) / max_ticks no step can fit (rounded out, none below (hi − lo) / (max − 1))
  double step = NiceAtOrAbove(std::max((hi - lo) / max_ticks, min_step));
  while (TickCount(lo, hi, step, span) > max_ticks) step = NextNiceStep(step);
  return step;
}

TickAxis NiceTicks(double lo, double hi, int max_ticks, double min_step) {
  max_ticks = std::max(max_ticks, 2);
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -1, hi = 1;
  if (lo > hi) std::swap(lo, hi);
  if (!(hi - lo > 1e-12 * std::max(1.0, std::fabs(hi)))) {
    const double half = std::max(0.1 * std::fabs(0.5 * (lo + hi)), 0.05);
    lo -= half;
    hi += half;
  }
  TickAxis axis;
  const double pad = 0.04 * (hi - lo);
  axis.lo = lo - pad;
  axis.hi = hi + pad;
  const double step = NiceStep(axis.lo, axis.hi, max_ticks, TickSpan::kInside, min_step);
  axis.step = step;
  for (double k = std::ceil(axis.lo / step - 1e-9); k <= std::floor(axis.hi / step + 1e-9); k += 1) {
    axis.values.push_back(std::fabs(k) < 0.5 ? 0.0 : k * step);
  }

  const TickLabels labels = LabelTicks(axis.values, step);
  axis.labels = labels.labels;
  axis.exponent = labels.exponent;
  return axis;
}

TickLabels LabelTicks(const std::vector<double>& values, double step) {
  TickLabels out;
  // labels in units of 10^exponent when the numbers are tiny or huge
  double largest = 0;
  for (double v : values) largest = std::max(largest, std::fabs(v));
  if (largest > 0 && (largest < 1e-3 || largest >= 1e5)) {
    out.exponent = static_cast<int>(std::floor(std::log10(largest)));
  }
  const double unit = std::pow(10.0, out.exponent);
  // fewest decimals that make every label distinct and within step/100 of its value
  for (int decimals = 0; decimals <= 12; ++decimals) {
    std::vector<std::string> labels;
    bool exact = true;
    for (double v : values) {
      labels.push_back(Fixed(v / unit, decimals));
      exact = exact && std::fabs(std::stod(labels.back()) * unit - v) <= 0.01 * step;
    }
    std::vector<std::string> sorted = labels;
    std::sort(sorted.begin(), sorted.end());
    const bool distinct = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
    if ((exact && distinct) || decimals == 12) {
      out.labels = labels;
      break;
    }
  }
  return out;
}

bool LabelsClear(const std::vector<double>& centres, const std::vector<double>& extents, double text_height) {
  for (size_t k = 1; k < centres.size(); ++k) {
    if (centres[k] - centres[k - 1] < 0.5 * (extents[k] + extents[k - 1]) + 0.5 * text_height) return false;
  }
  return true;
}

std::string ExponentSuffix(int exponent) {
  if (exponent == 0) return "";
  return " (×10#u" + std::to_string(exponent) + "#d)";
}

Axis NiceAxis(double lo, double hi, int max_ticks) {
  max_ticks = std::max(max_ticks, 3);
  if (!Plottable(lo) || !Plottable(hi)) {
    lo = -1;
    hi = 1;
  }
  if (lo > hi) std::swap(lo, hi);
  if (!(hi - lo > 1e-9)) {
    const double half = std::max(0.1 * std::fabs(0.5 * (lo + hi)), 0.05);
    lo -= half;
    hi += half;
  }
  const double step = NiceStep(lo, hi, max_ticks, TickSpan::kRoundedOut);
  Axis axis;
  axis.lo = std::floor(lo / step + 1e-9) * step;
  axis.hi = std::ceil(hi / step - 1e-9) * step;
  axis.ticks = static_cast<int>(std::lround((axis.hi - axis.lo) / step)) + 1;
  // at most 12: tick labels go through fixed-size buffers in mjr_figure
  axis.decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 12);
  return axis;
}

Axis AxisOf(const double* v, size_t n, size_t stride, int max_ticks) {
  double lo = 0, hi = 0;
  bool seen = false;
  for (size_t k = 0; k < n; ++k) {
    const double x = v[k * stride];
    if (!Plottable(x)) continue;  // a diverged sample must not blow up the axes
    lo = seen ? std::min(lo, x) : x;
    hi = seen ? std::max(hi, x) : x;
    seen = true;
  }
  return NiceAxis(lo, hi, max_ticks);
}

}  // namespace xstiff
