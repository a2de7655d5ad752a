#include "viewer/panel_axes.h"

#include <algorithm>
#include <cmath>

namespace xstiff {

double NiceCeiling(double v) {
  if (!(v > 0) || !std::isfinite(v)) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double step : {1.0, 2.0, 5.0, 10.0}) {
    if (step * decade >= v * (1 - 1e-12)) return step * decade;
  }
  return 10 * decade;
}

void PanelAxes::Cover(double q_abs, double qd_abs) {
  // a point just past the edge moves the edge to the next 1-2-5 value, with room left
  if (q_abs > q) q = NiceCeiling(1.05 * q_abs);
  if (qd_abs > qd) qd = NiceCeiling(1.05 * qd_abs);
}

}  // namespace xstiff
