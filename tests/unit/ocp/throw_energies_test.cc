// The coupling energies of a throw (lib/ocp/throw_energies.h) on hand matrices; the replay
// that fills its energy columns is tested in tests/e2e/ocp_replay_test.cc.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "ocp/throw_energies.h"

namespace xstiff {
namespace {

TEST(ThrowEnergies, CrossTermsVanishForADiagonalK) {
  const Eigen::Vector3d theta(0.1, -0.4, 0.9), q(0.3, 0.2, -0.1);
  EXPECT_EQ(CrossCouplingEnergies(Eigen::Matrix3d(Eigen::Vector3d(1, 2, 3).asDiagonal()), theta, q).norm(), 0.0);
  Eigen::Matrix3d K;
  K << 4, 1, 0, 1, 5, 2, 0, 2, 6;
  const Eigen::Vector3d e = CrossCouplingEnergies(K, theta, q);
  const Eigen::Vector3d d = theta - q;
  EXPECT_DOUBLE_EQ(e[0], 1 * d[1] * d[1]);
  EXPECT_DOUBLE_EQ(e[1], 1 * d[0] * d[0] + 2 * d[2] * d[2]);
  EXPECT_DOUBLE_EQ(e[2], 2 * d[1] * d[1]);
}

}  // namespace
}  // namespace xstiff
