// metrics/mode_energy.h: the energy share of the dominant frequency of Eq. (3), on motions built
// from known modes.
#include "metrics/mode_energy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xstiff {
namespace {

// q(t) = q_ref + Σ a_i ζ_i cos(ω_i t) for the modes of (M, K), sampled over many periods
void ModalMotion(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const Eigen::VectorXd& a, Eigen::MatrixXd& q,
                 Eigen::MatrixXd& qd) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  const int T = 20000;
  const double dt = 1e-3;
  q.setZero(T, M.rows());
  qd.setZero(T, M.rows());
  for (int k = 0; k < T; ++k) {
    for (int i = 0; i < M.rows(); ++i) {
      const double w = std::sqrt(es.eigenvalues()[i]);
      q.row(k) += a[i] * std::cos(w * k * dt) * es.eigenvectors().col(i).transpose();
      qd.row(k) -= a[i] * w * std::sin(w * k * dt) * es.eigenvectors().col(i).transpose();
    }
  }
}

const Eigen::Matrix2d kM = (Eigen::Matrix2d() << 2.0, 0.6, 0.6, 0.5).finished();

TEST(ModeEnergy, UnderAScaledInertiaEveryMotionIsOneFrequency) {
  Eigen::MatrixXd q, qd;
  const Eigen::MatrixXd K = 50 * kM;
  ModalMotion(kM, K, Eigen::Vector2d(0.3, 0.2), q, qd);  // any shape: every direction is a mode of λ = 50
  EXPECT_NEAR(DominantModeEnergyShare(q, qd, kM, K, Eigen::Vector2d::Zero()), 1.0, 1e-12);
}

TEST(ModeEnergy, TwoDistinctModesShareTheEnergyAsTheirAmplitudesSay) {
  const Eigen::Matrix2d K = (Eigen::Matrix2d() << 80.0, 0.0, 0.0, 10.0).finished();
  Eigen::MatrixXd q, qd;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, kM);
  // equal energy ½ω²a² in each mode (mass-normalised ζ): a_i = 1/ω_i
  const Eigen::Vector2d a(1 / std::sqrt(es.eigenvalues()[0]), 1 / std::sqrt(es.eigenvalues()[1]));
  ModalMotion(kM, K, 0.1 * a, q, qd);
  EXPECT_NEAR(DominantModeEnergyShare(q, qd, kM, K, Eigen::Vector2d::Zero()), 0.5, 1e-3);
  ModalMotion(kM, K, 0.1 * Eigen::Vector2d(a[0], 0), q, qd);  // one mode alone
  EXPECT_NEAR(DominantModeEnergyShare(q, qd, kM, K, Eigen::Vector2d::Zero()), 1.0, 1e-9);
  EXPECT_TRUE(std::isnan(DominantModeEnergyShare(0 * q, 0 * qd, kM, K, Eigen::Vector2d::Zero())));  // no energy
}

}  // namespace
}  // namespace xstiff
