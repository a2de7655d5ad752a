// The coupling energies of a throw (lib/ocp/throw_energies.h) on hand matrices; the replay
// that fills its energy columns is tested in tests/e2e/ocp_replay_test.cc.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "ocp/throw_energies.h"
#include "ocp/throw_metrics.h"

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

namespace xstiff {
namespace {

// E_cross,i sums K_ij terms over j ≠ i: a joint whose row of K has no off-diagonal entry has
// E_cross,i ≡ 0 whatever the motion, and its metrics are listed as not applicable.
TEST(ThrowEnergies, ARowOfKWithoutCouplingMakesItsCrossEnergyMetricsNotApplicable) {
  Eigen::MatrixXd K(3, 3);
  K << 40, 0, 0,  //
      0, 30, 5,   //
      0, 5, 20;
  const auto zero = StructurallyZeroThrowMetrics(K, {"rot", "add", "elbow"});
  EXPECT_EQ(zero.size(), 3u);  // the three e_cross_last_quarter* metrics of rot only
  EXPECT_TRUE(zero.count("e_cross_last_quarter:rot"));
  EXPECT_TRUE(zero.count("e_cross_last_quarter_ratio:rot"));
  EXPECT_FALSE(zero.count("e_cross_last_quarter:add"));
  EXPECT_EQ(StructurallyZeroThrowMetrics(Eigen::Matrix2d::Identity() * 50, {"j1", "j2"}).size(), 6u);  // diagonal K
}

}  // namespace
}  // namespace xstiff
