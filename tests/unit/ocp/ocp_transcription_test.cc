// The transcription's sparse derivatives against central differences of its own functions,
// on random seeded points: Jacobian of the defects, gradient of J, Hessian of the Lagrangian.
#include "ocp/throw_transcription.h"

#include <gtest/gtest.h>

#include "ocp_support.h"

namespace xstiff::test {
namespace {

class ThrowTranscriptionTest : public MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    problem_.model = model_.get();
    problem_.q0 = Eigen::Vector2d(0.3, -0.2);
    problem_.K = ScaledInertia(model_.get(), problem_.q0, 50.0);
    problem_.N = 6;
    problem_.T = 0.6;
  }
  Eigen::VectorXd RandomZ(const ThrowTranscription& tr, std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> uni(-1.5, 1.5);
    Eigen::VectorXd z(tr.layout().NumVariables());
    for (int i = 0; i < z.size(); ++i) z[i] = uni(rng);
    return z;
  }
  // dense matrix from triplets
  static Eigen::MatrixXd Dense(int rows, int cols, const std::vector<int>& r,
                               const std::vector<int>& c, const std::vector<double>& v) {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(rows, cols);
    for (size_t e = 0; e < v.size(); ++e) D(r[e], c[e]) += v[e];
    return D;
  }
  ThrowProblem problem_;
};

TEST_F(ThrowTranscriptionTest, JacobianMatchesCentralDifferences) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
  ThrowTranscription tr(problem_, model);
  const HermiteSimpsonLayout& L = tr.layout();
  std::mt19937_64 rng(21);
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
    EXPECT_LT((J - ref).cwiseAbs().maxCoeff(), 1e-6 * (1 + ref.cwiseAbs().maxCoeff()));
  }
}

TEST_F(ThrowTranscriptionTest, ObjectiveGradientMatchesCentralDifferences) {
  for (ObjectiveKind kind : {ObjectiveKind::kSpeed, ObjectiveKind::kSpeedSquared,
                             ObjectiveKind::kDirection}) {
    problem_.objective = kind;
    problem_.direction = Eigen::Vector3d(1, 0, 1);
    const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
    ThrowTranscription tr(problem_, model);
    std::mt19937_64 rng(23);
    Eigen::VectorXd z = RandomZ(tr, rng), grad(z.size());
    tr.ObjectiveGradient(z.data(), grad.data());
    const double eps = 1e-5;
    for (int i = 0; i < z.size(); ++i) {
      const double z0 = z[i];
      z[i] = z0 + eps;
      const double fp = tr.Objective(z.data());
      z[i] = z0 - eps;
      const double fm = tr.Objective(z.data());
      z[i] = z0;
      EXPECT_NEAR(grad[i], (fp - fm) / (2 * eps), 1e-7) << ToString(kind) << " i " << i;
    }
  }
}

TEST_F(ThrowTranscriptionTest, HessianMatchesDifferencesOfLagrangianGradient) {
  // ∇L(z) = σ∇J + Jcᵀλ from the transcription's own first derivatives
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
  ThrowTranscription tr(problem_, model);
  const HermiteSimpsonLayout& L = tr.layout();
  std::mt19937_64 rng(29);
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
    ASSERT_GE(hr[e], hc[e]) << "Ipopt wants the lower triangle";
    if (hr[e] != hc[e]) H(hc[e], hr[e]) = hv[e];
  }
  // the reference differences first differences: a larger step keeps its round-off
  // (≈ 1e-16·|a| / fd_step / eps) below its truncation error
  Eigen::MatrixXd ref(z.size(), z.size());
  const double eps = 1e-4;
  for (int i = 0; i < z.size(); ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp[i] += eps;
    zm[i] -= eps;
    ref.col(i) = (grad_lagrangian(zp) - grad_lagrangian(zm)) / (2 * eps);
  }
  Eigen::Index worst_r, worst_c;
  const double worst = (H - ref).cwiseAbs().maxCoeff(&worst_r, &worst_c);
  EXPECT_LT(worst, 1e-5 * (1 + ref.cwiseAbs().maxCoeff()))
      << "at (" << worst_r << ", " << worst_c << "): " << H(worst_r, worst_c) << " vs "
      << ref(worst_r, worst_c);
}

TEST_F(ThrowTranscriptionTest, BoundsFixTheBalancedInitialState) {
  problem_.q0 = Eigen::Vector2d(0.5, 0.4);
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), problem_.K);
  ThrowTranscription tr(problem_, model);
  const int nz = tr.layout().NumVariables();
  Eigen::VectorXd zl(nz), zu(nz);
  tr.Bounds(zl.data(), zu.data());
  EXPECT_EQ(zl.head(6), zu.head(6));
  EXPECT_EQ(zl.segment(2, 2), problem_.q0);
  EXPECT_EQ(zl.segment(4, 2), Eigen::Vector2d::Zero());
  EXPECT_EQ(zu[6], problem_.theta_dot_max);
  EXPECT_EQ(zl[nz - 1], -problem_.theta_dot_max);
  // θ0 balances gravity: the rest state has zero acceleration
  ElasticJointData data = MakeElasticJointData(model);
  Eigen::VectorXd xdot(6);
  Dynamics(model, data, zl.data(), Eigen::Vector2d::Zero().eval().data(), xdot.data());
  EXPECT_LT(xdot.norm(), 1e-12);
}

}  // namespace
}  // namespace xstiff::test
