// The torque-controlled throw's motor row, Eq. (9) (ocp/motor_dynamics.h), and the transcription
// on the 4n state: the constant Jacobian block against central differences, Eq. (9) itself, the
// whole defect Jacobian and the Lagrangian's Hessian against differences, the bounds.
#include "ocp/motor_dynamics.h"

#include <gtest/gtest.h>

#include "ocp/motor_rate_shape.h"
#include "ocp/solve_throw.h"
#include "ocp/throw_transcription.h"
#include "ocp_support.h"

namespace xstiff::test {
namespace {

class MotorDynamicsTest : public MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    problem_.model = model_.get();
    problem_.q0 = Eigen::Vector2d(0.3, -0.2);
    problem_.K = ScaledInertia(model_.get(), problem_.q0, 50.0);  // coupled: B⁻¹K is full
    problem_.N = 5;
    problem_.T = 0.5;
    Eigen::Matrix2d B;
    B << 0.05, 0.01, 0.01, 0.02;  // a full B, so that no block is diagonal by accident
    problem_.motor = MotorOcp{B, Eigen::Vector2d(3.0, 1.5)};
  }
  static Eigen::MatrixXd Dense(int rows, int cols, const std::vector<int>& r, const std::vector<int>& c,
                               const std::vector<double>& v) {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(rows, cols);
    for (size_t e = 0; e < v.size(); ++e) D(r[e], c[e]) += v[e];
    return D;
  }
  Eigen::VectorXd RandomZ(const ThrowTranscription& tr, std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> uni(-1.5, 1.5);
    Eigen::VectorXd z(tr.layout().NumVariables());
    for (int i = 0; i < z.size(); ++i) z[i] = uni(rng);
    return z;
  }
  ThrowProblem problem_;
};

TEST_F(MotorDynamicsTest, MotorRowIsEquationNineAndItsJacobianMatchesDifferences) {
  const MotorRow row = MakeMotorRow(problem_.motor->B, problem_.K);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-2, 2);
  Eigen::VectorXd y(6);  // [θ, q, τ]
  for (int i = 0; i < 6; ++i) y[i] = uni(rng);
  auto acc = [&](const Eigen::VectorXd& yy) { return MotorAcceleration(row, yy.data(), yy.data() + 2, yy.data() + 4); };
  // B θ̈ + K(θ − q) = τ
  const Eigen::VectorXd theta_acc = acc(y);
  const Eigen::VectorXd residual =
      problem_.motor->B * theta_acc + problem_.K * (y.head(2) - y.segment(2, 2)) - y.tail(2);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * (1 + problem_.K.cwiseAbs().maxCoeff()));
  // linear: central differences are exact up to round-off (≈ 1e-16·|θ̈|/eps ≈ 1e-9 here)
  Eigen::MatrixXd ref(2, 6);
  const double eps = 1e-5;
  for (int i = 0; i < 6; ++i) {
    Eigen::VectorXd yp = y, ym = y;
    yp[i] += eps;
    ym[i] -= eps;
    ref.col(i) = (acc(yp) - acc(ym)) / (2 * eps);
  }
  EXPECT_LT((row.jacobian - ref).cwiseAbs().maxCoeff(), 1e-7 * (1 + ref.cwiseAbs().maxCoeff()));
}

TEST_F(MotorDynamicsTest, TranscriptionJacobianMatchesCentralDifferences) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
  ThrowTranscription tr(problem_, model);
  const HermiteSimpsonLayout& L = tr.layout();
  ASSERT_TRUE(L.motor);
  EXPECT_EQ(L.nx(), 8);
  EXPECT_EQ(L.NumConstraints(), problem_.N * 16);
  std::mt19937_64 rng(31);
  const int nnz = L.JacobianNonzeros();
  std::vector<int> r(nnz), c(nnz);
  std::vector<double> v(nnz);
  tr.JacobianStructure(r.data(), c.data());
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd z = RandomZ(tr, rng);
    tr.JacobianValues(z.data(), v.data());
    const Eigen::MatrixXd J = Dense(L.NumConstraints(), L.NumVariables(), r, c, v);
    Eigen::MatrixXd ref(L.NumConstraints(), L.NumVariables());
    Eigen::VectorXd cp(L.NumConstraints()), cm(L.NumConstraints());
    const double eps = 1e-6;
    for (int i = 0; i < z.size(); ++i) {
      const double z0 = z[i];
      z[i] = z0 + eps;
      tr.Constraints(z.data(), cp.data());
      z[i] = z0 - eps;
      tr.Constraints(z.data(), cm.data());
      z[i] = z0;
      ref.col(i) = (cp - cm) / (2 * eps);
    }
    // the same tolerance as the ideal transcription's test: the acceleration rows' truncation
    EXPECT_LT((J - ref).cwiseAbs().maxCoeff(), 1e-6 * (1 + ref.cwiseAbs().maxCoeff()));
    // every nonzero of the differences is in the structure (nothing left out of the pattern)
    Eigen::MatrixXd pattern = Eigen::MatrixXd::Zero(L.NumConstraints(), L.NumVariables());
    for (int e = 0; e < nnz; ++e) pattern(r[e], c[e]) = 1;
    EXPECT_LT((ref.array() * (1 - pattern.array())).abs().maxCoeff(), 1e-6);
  }
}

TEST_F(MotorDynamicsTest, HessianMatchesDifferencesOfLagrangianGradient) {
  // the motor rows are linear: the Hessian is the ideal one's, on the first 3n of each point
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
  ThrowTranscription tr(problem_, model);
  const HermiteSimpsonLayout& L = tr.layout();
  std::mt19937_64 rng(37);
  const int nnz = L.JacobianNonzeros(), hnz = L.HessianNonzeros();
  std::vector<int> r(nnz), c(nnz), hr(hnz), hc(hnz);
  std::vector<double> v(nnz), hv(hnz);
  tr.JacobianStructure(r.data(), c.data());
  tr.HessianStructure(hr.data(), hc.data());
  Eigen::VectorXd z = RandomZ(tr, rng), lambda(L.NumConstraints());
  for (int i = 0; i < lambda.size(); ++i) lambda[i] = std::uniform_real_distribution<double>(-1, 1)(rng);
  const double sigma = 0.7;
  auto grad_lagrangian = [&](const Eigen::VectorXd& zz) {
    Eigen::VectorXd g(zz.size());
    tr.ObjectiveGradient(zz.data(), g.data());
    tr.JacobianValues(zz.data(), v.data());
    return Eigen::VectorXd(sigma * g + Dense(L.NumConstraints(), L.NumVariables(), r, c, v).transpose() * lambda);
  };
  tr.HessianValues(z.data(), sigma, lambda.data(), hv.data());
  Eigen::MatrixXd H = Dense(L.NumVariables(), L.NumVariables(), hr, hc, hv);
  for (int e = 0; e < hnz; ++e) {
    if (hr[e] != hc[e]) H(hc[e], hr[e]) = hv[e];
  }
  Eigen::MatrixXd ref(z.size(), z.size());
  const double eps = 1e-4;  // as the ideal transcription's test: round-off below truncation
  for (int i = 0; i < z.size(); ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp[i] += eps;
    zm[i] -= eps;
    ref.col(i) = (grad_lagrangian(zp) - grad_lagrangian(zm)) / (2 * eps);
  }
  EXPECT_LT((H - ref).cwiseAbs().maxCoeff(), 1e-5 * (1 + ref.cwiseAbs().maxCoeff()));
}

TEST_F(MotorDynamicsTest, MotorRateShapeRowsAreTheCubicsControlPointsAndTheirJacobianIsExact) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
  ThrowTranscription tr(problem_, model);
  const HermiteSimpsonLayout& L = tr.layout();
  const MotorRow& row = *tr.motor_row();
  const int rows = MotorRateShapeRows(L), nnz = MotorRateShapeNonzeros(L);
  ASSERT_EQ(rows, 2 * problem_.N * 2);
  std::mt19937_64 rng(41);
  Eigen::VectorXd z = RandomZ(tr, rng);
  std::vector<int> r(nnz), c(nnz);
  std::vector<double> v(nnz);
  MotorRateShapeJacobian(L, tr.h(), row, 0, r.data(), c.data(), nullptr);
  MotorRateShapeJacobian(L, tr.h(), row, 0, nullptr, nullptr, v.data());
  const Eigen::MatrixXd J = Dense(rows, L.NumVariables(), r, c, v);
  Eigen::VectorXd cp(rows), cm(rows), c0(rows);
  MotorRateShapeValues(L, tr.h(), row, z.data(), c0.data());
  const double eps = 1e-5;  // linear rows: differences exact up to round-off
  for (int i = 0; i < z.size(); ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp[i] += eps;
    zm[i] -= eps;
    MotorRateShapeValues(L, tr.h(), row, zp.data(), cp.data());
    MotorRateShapeValues(L, tr.h(), row, zm.data(), cm.data());
    EXPECT_LT(((cp - cm) / (2 * eps) - J.col(i)).cwiseAbs().maxCoeff(), 1e-6 * (1 + J.cwiseAbs().maxCoeff())) << i;
  }
  // linear: the rows at z are J z (no constant term)
  EXPECT_LT((J * z - c0).cwiseAbs().maxCoeff(), 1e-9 * (1 + c0.cwiseAbs().maxCoeff()));
  // c⁺ of joint 0 on interval 0 is θ̇_a + (h/3) θ̈_a, the cubic's second Bernstein point
  const Eigen::VectorXd acc = MotorAcceleration(row, z.data(), z.data() + 2, z.data() + 8);
  EXPECT_NEAR(c0[0], z[6] + tr.h() / 3 * acc[0], 1e-12 * (1 + std::abs(c0[0])));
}

TEST_F(MotorDynamicsTest, BoundsFixTheRestStateAndLimitTorqueAndMotorRate) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
  ThrowTranscription tr(problem_, model);
  const HermiteSimpsonLayout& L = tr.layout();
  const int nz = L.NumVariables();
  Eigen::VectorXd zl(nz), zu(nz);
  tr.Bounds(zl.data(), zu.data());
  EXPECT_EQ(zl.head(8), zu.head(8));  // x(0) = [θ0, q0, 0, 0]
  EXPECT_EQ(zl.segment(2, 2), problem_.q0);
  EXPECT_EQ(zl.segment(4, 4), Eigen::Vector4d::Zero());
  const int j = 3;  // a free point: θ̇ within θ̇_max, τ_i within tau_max_i
  EXPECT_EQ(zu[L.Var(j, 6)], problem_.theta_dot_max);
  EXPECT_EQ(zl[L.Var(j, 7)], -problem_.theta_dot_max);
  EXPECT_EQ(zu[L.Var(j, 8)], 3.0);
  EXPECT_EQ(zl[L.Var(j, 9)], -1.5);
  EXPECT_EQ(tr.ControlBound(1), 1.5);
  // θ0 balances gravity: the links are at rest, and the motor holds the spring, τ = K(θ0 − q0) = g(q0)
  ElasticJointData data = MakeElasticJointData(model);
  const MotorRow row = MakeMotorRow(problem_.motor->B, problem_.K);
  Eigen::VectorXd xdot(8);
  const Eigen::VectorXd hold = problem_.K * (zl.head(2) - zl.segment(2, 2));
  FullDynamics(model, data, row, zl.data(), hold.data(), xdot.data());
  EXPECT_LT(xdot.norm(), 1e-12);
  // the rest guess is that equilibrium: its defects vanish
  const Trajectory rest = RestGuess(tr, problem_.T);
  EXPECT_LT(tr.MaxDefect(tr.Pack(rest).data()), 1e-12);
  EXPECT_GT(hold.norm(), 1.0);  // N·m: q0 is not hanging, so the test holds something
}

}  // namespace
}  // namespace xstiff::test
