// Axes of ranges with NaN and Inf values stay finite and wide. The figures drawn from such
// recordings run in forked children: tests/e2e/render_nonfinite_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "render/mjv_figure.h"

namespace xstiff {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RenderNonFinite, AxesOfNonFiniteRangesAreFiniteAndWide) {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {kNaN, 1}, {0, kNaN}, {-kInf, kInf}, {1e300, 1e300}, {-1e300, 1e300}, {2, 1}, {5, 5}}) {
    const Axis a = NiceAxis(lo, hi, 6);
    EXPECT_TRUE(std::isfinite(a.lo) && std::isfinite(a.hi)) << lo << " " << hi;
    EXPECT_GT(a.hi - a.lo, 0) << lo << " " << hi;
    EXPECT_LE(a.ticks, 6);
    EXPECT_LE(a.decimals, 12);
  }
  const double values[] = {kNaN, kInf, -kInf, 1e300};
  const Axis none = AxisOf(values, 4, 1);
  EXPECT_TRUE(std::isfinite(none.lo) && std::isfinite(none.hi) && none.hi > none.lo);
}

}  // namespace
}  // namespace xstiff
