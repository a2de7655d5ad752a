// Shared scaffolding of the optimal-control tests (tests/ocp_*_test.cc): the double
// pendulum from its MJCF, random seeded states, and a closed-form planar double pendulum templated on the scalar so that
// complex-step differentiation gives derivatives exact to round-off (the reference for the
// finite differences on MuJoCo). Closed form: hinges about y, q = 0 hanging down, q2 relative
// to link 1, centres of mass at c_i from the joint, inertia I_i about the centre (Spong, Ch. 7).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "common/errors.h"
#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "ocp/elastic_dynamics.h"
#include "test_support.h"

namespace xstiff::test {

inline std::string DoublePendulumPath() { return SourcePath("models/double_pendulum.xml"); }
inline std::string ShoulderArmPath() { return SourcePath("models/shoulder_arm.xml"); }

// K = lambda_s · M(q0), Eq. (10)
inline Eigen::MatrixXd ScaledInertia(const mjModel* m, const Eigen::VectorXd& q0, double lambda_s) {
  DataPtr d = MakeData(m);
  return lambda_s * MassMatrix(m, d.get(), q0);
}

// The double pendulum loaded for each test (a MuJoCo warning fails the test, as everywhere:
// test_main.cc).
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override { model_ = LoadModel(DoublePendulumPath()); }
  // x = [θ, q, q̇] with entries in ±range
  Eigen::VectorXd RandomState(std::mt19937_64& rng, double range = 2.0) const {
    std::uniform_real_distribution<double> uni(-range, range);
    Eigen::VectorXd x(3 * model_->nv);
    for (int i = 0; i < x.size(); ++i) x[i] = uni(rng);
    return x;
  }
  ModelPtr model_;
};

// the closed-form double pendulum of models/double_pendulum.xml (docs/models.md)

struct DoublePendulumParameters {
  double m1 = 5.0, m2 = 4.6;        // kg
  double l1 = 0.34;                 // m
  double c1 = 0.17, c2 = 0.17;      // m
  double I1 = 0.0453, I2 = 0.0492;  // kg m²
  double g = 9.81;                  // m/s²
};

template <typename S>
Eigen::Matrix<S, 2, 2> ClosedFormM(const DoublePendulumParameters& p, const S& q2) {
  using std::cos;
  const S c = cos(q2);
  Eigen::Matrix<S, 2, 2> M;
  M(0, 0) = p.I1 + p.m1 * p.c1 * p.c1 + p.I2 +
            p.m2 * (p.l1 * p.l1 + p.c2 * p.c2 + 2 * p.l1 * p.c2 * c);
  M(0, 1) = M(1, 0) = p.I2 + p.m2 * (p.c2 * p.c2 + p.l1 * p.c2 * c);
  M(1, 1) = S(p.I2 + p.m2 * p.c2 * p.c2);
  return M;
}

// h = C(q, q̇) q̇ + g(q)
template <typename S>
Eigen::Matrix<S, 2, 1> ClosedFormH(const DoublePendulumParameters& p,
                                   const Eigen::Matrix<S, 2, 1>& q,
                                   const Eigen::Matrix<S, 2, 1>& qd) {
  using std::sin;
  const S beta = p.m2 * p.l1 * p.c2 * sin(q[1]);
  const S s1 = sin(q[0]), s12 = sin(q[0] + q[1]);
  Eigen::Matrix<S, 2, 1> h;
  h[0] = -beta * (S(2) * qd[0] * qd[1] + qd[1] * qd[1]) +
         (p.m1 * p.c1 + p.m2 * p.l1) * p.g * s1 + p.m2 * p.c2 * p.g * s12;
  h[1] = beta * qd[0] * qd[0] + p.m2 * p.c2 * p.g * s12;
  return h;
}

// Eq. (12): a = M⁻¹(−h − K(q − θ)); x = [θ, q, q̇]
template <typename S>
Eigen::Matrix<S, 2, 1> ClosedFormAcceleration(const DoublePendulumParameters& p,
                                              const Eigen::Matrix2d& K,
                                              const Eigen::Matrix<S, 6, 1>& x) {
  const Eigen::Matrix<S, 2, 1> theta = x.template segment<2>(0);
  const Eigen::Matrix<S, 2, 1> q = x.template segment<2>(2);
  const Eigen::Matrix<S, 2, 1> qd = x.template segment<2>(4);
  const Eigen::Matrix<S, 2, 2> M = ClosedFormM<S>(p, q[1]);
  const Eigen::Matrix<S, 2, 1> r = -ClosedFormH<S>(p, q, qd) - K.cast<S>() * (q - theta);
  // 2 x 2 inverse written out (Eigen's LU needs ordering on the scalar)
  const S det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  Eigen::Matrix<S, 2, 1> a;
  a[0] = (M(1, 1) * r[0] - M(0, 1) * r[1]) / det;
  a[1] = (-M(1, 0) * r[0] + M(0, 0) * r[1]) / det;
  return a;
}

// ∂a/∂x (2 x 6) by complex step, exact to round-off
inline Eigen::Matrix<double, 2, 6> ClosedFormAccelerationJacobian(
    const DoublePendulumParameters& p, const Eigen::Matrix2d& K,
    const Eigen::Matrix<double, 6, 1>& x) {
  using C = std::complex<double>;
  const double step = 1e-30;
  Eigen::Matrix<double, 2, 6> A;
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<C, 6, 1> xc = x.cast<C>();
    xc[j] += C(0, step);
    A.col(j) = ClosedFormAcceleration<C>(p, K, xc).imag() / step;
  }
  return A;
}

// ∇²(μᵀ a) (6 x 6): complex step in one direction, central differences of it in the other
// (error O(δ²) ≈ 1e-10 at δ = 1e-5)
inline Eigen::Matrix<double, 6, 6> ClosedFormAccelerationHessian(
    const DoublePendulumParameters& p, const Eigen::Matrix2d& K,
    const Eigen::Matrix<double, 6, 1>& x, const Eigen::Vector2d& mu) {
  const double delta = 1e-5;
  Eigen::Matrix<double, 6, 6> H;
  for (int i = 0; i < 6; ++i) {
    Eigen::Matrix<double, 6, 1> xp = x, xm = x;
    xp[i] += delta;
    xm[i] -= delta;
    const Eigen::Matrix<double, 1, 6> gp = mu.transpose() * ClosedFormAccelerationJacobian(p, K, xp);
    const Eigen::Matrix<double, 1, 6> gm = mu.transpose() * ClosedFormAccelerationJacobian(p, K, xm);
    H.row(i) = (gp - gm) / (2 * delta);
  }
  return 0.5 * (H + H.transpose());
}

}  // namespace xstiff::test
