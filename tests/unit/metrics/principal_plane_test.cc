// The plane an end-effector path mostly lies in (metrics/principal_plane.h).
#include "metrics/principal_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace xstiff {
namespace {

TEST(PrincipalPlane, LineAtFortyFiveDegreesIsFoundWithTinySecondVariance) {
  std::vector<double> points;
  for (int k = 0; k < 200; ++k) {
    const double s = 0.01 * (k - 100), wobble = 1e-3 * std::sin(0.7 * k);
    points.insert(points.end(), {0.5 + s / std::sqrt(2.0), wobble, 0.2 + s / std::sqrt(2.0)});
  }
  const PrincipalPlane plane = FitPrincipalPlane(points.data(), points.size() / 3);
  EXPECT_NEAR(plane.axis[0][0], 1 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(plane.axis[0][1], 0, 1e-4);
  EXPECT_NEAR(plane.axis[0][2], 1 / std::sqrt(2.0), 1e-4);
  EXPECT_LT(plane.variance[1] / plane.variance[0], 1e-4);
  EXPECT_NEAR(plane.mean[0], 0.5 - 0.01 / std::sqrt(2.0) / 2, 1e-3);
}

}  // namespace
}  // namespace xstiff
