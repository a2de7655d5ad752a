// A variable stiffness as a state of the throw (issue 30): the tape's derivatives along s, the
// transcription's Jacobian and Hessian against differences, w_max = 0 against the fixed-stiffness
// optimum, the energy balance with the stiffness mechanism's work, s(t) within its bounds between
// the points.
#include <gtest/gtest.h>

#include <random>

#include "ocp/bound_scaling.h"
#include "ocp/refine_throw.h"
#include "ocp/solve_throw.h"
#include "ocp/stiffness_power.h"
#include "ocp/taped_acceleration.h"
#include "ocp/throw_transcription.h"
#include "ocp_support.h"
#include "stiffness/vsa_family.h"

namespace xstiff::test {
namespace {

Eigen::MatrixXd Dense(int rows, int cols, const std::vector<int>& r, const std::vector<int>& c,
                      const std::vector<double>& v) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(rows, cols);
  for (size_t e = 0; e < v.size(); ++e) D(r[e], c[e]) += v[e];
  return D;
}

// Fig. 10 coupled (K = 50·M(q0), hanging, T = 1 s, θ̇_max = 2 rad/s) on a coarse grid
ThrowProblem Fig10Coarse(const mjModel* m, int N) {
  ThrowProblem p;
  p.model = m;
  p.q0 = Eigen::Vector2d::Zero();
  p.K = ScaledInertia(m, p.q0, 50.0);
  p.T = 1.0;
  p.theta_dot_max = 2.0;
  p.N = N;
  p.seed = 1;
  p.multistart = 1;
  return p;
}

// the problem with its K made a member of a VSA family, s ∈ [lo, hi]·s0
ThrowProblem WithVsa(ThrowProblem p, VsaKind kind, double lo, double hi, double w_max) {
  DataPtr d = MakeData(p.model);
  const VsaFamily f = MakeVsaFamily(kind, MassMatrix(p.model, d.get(), p.q0), p.K);
  EXPECT_LT(f.residual, 1e-12);
  VsaOcp v;
  v.basis = f.basis;
  v.s0 = f.s0;
  v.s_min = lo * f.s0;
  v.s_max = hi * f.s0;
  v.w_max = w_max;
  p.K = v.K(v.s0.data());
  p.vsa = v;
  return p;
}

class VsaTest : public MujocoTest {};

TEST_F(VsaTest, FamiliesFitTheirOwnMembersAndRefuseOthers) {
  DataPtr d = MakeData(model_.get());
  const Eigen::MatrixXd M = MassMatrix(model_.get(), d.get(), Eigen::Vector2d::Zero());
  const VsaFamily coupled = MakeVsaFamily(VsaKind::kCoupled, M, 50 * M);
  EXPECT_NEAR(coupled.s0[0], 50, 1e-12);
  EXPECT_LT(coupled.residual, 1e-14);
  const VsaFamily each = MakeVsaFamily(VsaKind::kUncoupledEach, M, Eigen::Vector2d(30, 7).asDiagonal());
  EXPECT_NEAR(each.s0[0], 30, 1e-12);
  EXPECT_NEAR(each.s0[1], 7, 1e-12);
  EXPECT_LT(each.residual, 1e-14);
  // a diagonal K with unequal k is no uncoupled_common member, a coupled K no diagonal one
  EXPECT_GT(MakeVsaFamily(VsaKind::kUncoupledCommon, M, Eigen::Vector2d(30, 7).asDiagonal()).residual, 0.1);
  EXPECT_GT(MakeVsaFamily(VsaKind::kUncoupledEach, M, 50 * M).residual, 0.1);
}

TEST_F(VsaTest, TapeAlongStiffnessMatchesTheFixedTapeAndDifferences) {
  const ElasticJointModel model = MakeElasticJointModel(model_.get(), ScaledInertia(model_.get(), Eigen::Vector2d::Zero(), 50));
  ASSERT_TRUE(model.exact_derivatives);
  DataPtr d = MakeData(model_.get());
  const Eigen::MatrixXd M0 = MassMatrix(model_.get(), d.get(), Eigen::Vector2d::Zero());
  const std::vector<std::vector<Eigen::MatrixXd>> bases = {
      {M0}, {Eigen::Matrix2d::Identity()}, {Eigen::Vector2d(1, 0).asDiagonal(), Eigen::Vector2d(0, 1).asDiagonal()}};
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> uni(-1.5, 1.5), pos(10, 90);
  for (const auto& basis : bases) {
    const int ns = static_cast<int>(basis.size());
    const TapedAcceleration vsa(model.tree, basis);
    TapeWork work;
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd x(6 + ns);
      for (int i = 0; i < 6; ++i) x[i] = uni(rng);
      for (int j = 0; j < ns; ++j) x[6 + j] = pos(rng);
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2, 2);
      for (int j = 0; j < ns; ++j) K += x[6 + j] * basis[j];
      // the value is Eq. (12)'s with K = K(s): the fixed tape at that K, to round-off
      const TapedAcceleration fixed(model.tree, K);
      Eigen::VectorXd a, a_fixed;
      Eigen::MatrixXd A, A_fixed;
      vsa.Jacobian(x.data(), a, A, work);
      fixed.Jacobian(x.data(), a_fixed, A_fixed, work);
      EXPECT_LT((a - a_fixed).norm(), 1e-12 * (1 + a.norm()));
      EXPECT_LT((A.leftCols(6) - A_fixed).cwiseAbs().maxCoeff(), 1e-10 * (1 + A_fixed.cwiseAbs().maxCoeff()));
      // ∂a/∂s_j = −M(q)⁻¹ K_j (q − θ): central differences, exact for a linear function up to
      // round-off (≈ 1e-16·|a|/eps ≈ 1e-9 at eps = 1e-4 rad... here N·m/rad)
      const double eps = 1e-4;
      for (int j = 0; j < ns; ++j) {
        Eigen::VectorXd xp = x, xm = x, ap, am;
        xp[6 + j] += eps;
        xm[6 + j] -= eps;
        vsa.Value(xp.data(), ap, work);
        vsa.Value(xm.data(), am, work);
        EXPECT_LT((A.col(6 + j) - (ap - am) / (2 * eps)).norm(), 1e-8 * (1 + A.col(6 + j).norm()));
      }
      // Hessian of μᵀa against differences of μᵀA, every direction (θ, q, q̇, s)
      const Eigen::Vector2d mu(0.7, -1.3);
      Eigen::MatrixXd H;
      vsa.Hessian(x.data(), mu.data(), H, work);
      ASSERT_EQ(H.rows(), 6 + ns);
      Eigen::MatrixXd ref(6 + ns, 6 + ns);
      const double step = 1e-5;  // truncation ~step² ≈ 1e-10
      for (int i = 0; i < 6 + ns; ++i) {
        Eigen::VectorXd xp = x, xm = x, ap, am;
        Eigen::MatrixXd Ap, Am;
        xp[i] += step;
        xm[i] -= step;
        vsa.Jacobian(xp.data(), ap, Ap, work);
        vsa.Jacobian(xm.data(), am, Am, work);
        ref.row(i) = mu.transpose() * (Ap - Am) / (2 * step);
      }
      EXPECT_LT((H - ref).cwiseAbs().maxCoeff(), 1e-6 * (1 + ref.cwiseAbs().maxCoeff()));
      // the structural zeros the transcription leaves out: ss and sq̇
      EXPECT_EQ(H.bottomRightCorner(ns, ns).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_LT(H.block(6, 4, ns, 2).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST_F(VsaTest, TranscriptionDerivativesMatchDifferences) {
  ThrowProblem p = Fig10Coarse(model_.get(), 4);
  p.q0 = Eigen::Vector2d(0.3, -0.2);
  p.K = ScaledInertia(model_.get(), p.q0, 50.0);
  for (VsaKind kind : {VsaKind::kCoupled, VsaKind::kUncoupledEach}) {
    const ThrowProblem vp = kind == VsaKind::kCoupled
                                ? WithVsa(p, kind, 0.5, 2, 100)
                                : WithVsa([&] { ThrowProblem q = p; q.K = Eigen::Vector2d(40, 12).asDiagonal(); return q; }(),
                                          kind, 0.5, 2, 100);
    const ElasticJointModel model = MakeElasticJointModel(model_.get(), vp.K);
    ThrowTranscription tr(vp, model);
    const HermiteSimpsonLayout& L = tr.layout();
    ASSERT_EQ(L.ns, kind == VsaKind::kCoupled ? 1 : 2);
    std::mt19937_64 rng(37);
    std::uniform_real_distribution<double> uni(-1.5, 1.5), pos(20, 80);
    Eigen::VectorXd z(L.NumVariables());
    for (int j = 0; j < L.NumPoints(); ++j) {
      for (int c = 0; c < L.nw(); ++c) {
        const bool s = c >= L.sx() && c < L.nx();
        z[L.Var(j, c)] = s ? pos(rng) : uni(rng);
      }
    }
    const int nnz = L.JacobianNonzeros(), hnz = L.HessianNonzeros();
    std::vector<int> r(nnz), c(nnz), hr(hnz), hc(hnz);
    std::vector<double> v(nnz), hv(hnz);
    tr.JacobianStructure(r.data(), c.data());
    tr.HessianStructure(hr.data(), hc.data());
    tr.JacobianValues(z.data(), v.data());
    const Eigen::MatrixXd J = Dense(L.NumConstraints(), L.NumVariables(), r, c, v);
    Eigen::MatrixXd ref(L.NumConstraints(), L.NumVariables());
    Eigen::VectorXd cp(L.NumConstraints()), cm(L.NumConstraints());
    const double eps = 1e-6;
    for (int i = 0; i < z.size(); ++i) {
      Eigen::VectorXd zp = z, zm = z;
      zp[i] += eps;
      zm[i] -= eps;
      tr.Constraints(zp.data(), cp.data());
      tr.Constraints(zm.data(), cm.data());
      ref.col(i) = (cp - cm) / (2 * eps);
    }
    EXPECT_LT((J - ref).cwiseAbs().maxCoeff(), 1e-6 * (1 + ref.cwiseAbs().maxCoeff())) << ToString(p.objective);
    // Hessian of the Lagrangian against differences of its gradient (σ∇J + Jcᵀλ)
    Eigen::VectorXd lambda(L.NumConstraints());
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
    Eigen::MatrixXd href(z.size(), z.size());
    const double step = 1e-4;  // first differences of exact gradients: truncation ~1e-8
    for (int i = 0; i < z.size(); ++i) {
      Eigen::VectorXd zp = z, zm = z;
      zp[i] += step;
      zm[i] -= step;
      href.col(i) = (grad_lagrangian(zp) - grad_lagrangian(zm)) / (2 * step);
    }
    EXPECT_LT((H - href).cwiseAbs().maxCoeff(), 1e-5 * (1 + href.cwiseAbs().maxCoeff()));
  }
}

TEST_F(VsaTest, ZeroRateGivesTheFixedStiffnessOptimum) {
  // w_max = 0 holds s ≡ s0 through the defects: the fixed-stiffness problem with ns more states
  // and controls pinned. Same grid, same seeded start (the guess keeps s ≡ s0, w ≡ 0).
  const ThrowProblem fixed = Fig10Coarse(model_.get(), 30);
  const ThrowResult a = SolveThrow(fixed);
  ASSERT_TRUE(a.success()) << a.stats.status_name;
  for (VsaKind kind : {VsaKind::kCoupled}) {
    const ThrowResult b = SolveThrow(WithVsa(fixed, kind, 0.5, 2, 0));
    ASSERT_TRUE(b.success()) << b.stats.status_name;
    // 1e-6 relative (issue 30): Ipopt's tol is 1e-8, the two iterate alike; measured 4e-10
    // (8.039900087 against 8.039900084 m/s), uncoupled equal to the printed digits
    EXPECT_NEAR(b.stats.ee_speed, a.stats.ee_speed, 1e-6 * a.stats.ee_speed);
    EXPECT_LT((b.trajectory.x.col(6).array() - 50).abs().maxCoeff(), 1e-9);
  }
  // the uncoupled Fig. 10 spring, diag(K_c) (the paper's equal-λ uncoupled throw), each k its own state
  ThrowProblem uncoupled = fixed;
  uncoupled.K = Eigen::MatrixXd(fixed.K.diagonal().asDiagonal());
  const ThrowResult c = SolveThrow(uncoupled);
  ASSERT_TRUE(c.success()) << c.stats.status_name;
  const ThrowResult e = SolveThrow(WithVsa(uncoupled, VsaKind::kUncoupledEach, 0.5, 2, 0));
  ASSERT_TRUE(e.success()) << e.stats.status_name;
  EXPECT_NEAR(e.stats.ee_speed, c.stats.ee_speed, 1e-6 * c.stats.ee_speed);
}

// optimal_control.scaling: bounds (bound_scaling.h): s in units of s_max, w of w_max, the rest
// as it is; a row by Ipopt's gradient rule in the scaled variables.
TEST(BoundScaling, StiffnessColumnsInUnitsOfTheirBoundsAndRowsByTheGradientRule) {
  HermiteSimpsonLayout layout;
  layout.n = 2;
  layout.N = 1;
  layout.ns = 1;
  VsaOcp v;
  v.basis = {Eigen::Matrix2d::Identity()};
  v.s0 = Eigen::VectorXd::Constant(1, 50);
  v.s_min = Eigen::VectorXd::Constant(1, 25);
  v.s_max = Eigen::VectorXd::Constant(1, 100);
  v.w_max = 1000;
  const int s_col = layout.Var(1, layout.sx()), w_col = layout.Var(2, layout.wx()), q_col = layout.Var(0, 2);
  // row 0: ∂/∂q = 250 → 0.4; row 1: ∂/∂s = 0.5, i.e. 50 in units of s_max → 1; row 2: ∂/∂s = 2
  // → 200 → 0.5; row 3: ∂/∂w = 0.2 → 200 → 0.5
  const NlpScaling sc = BoundScaling(layout, v, 4, {0, 1, 2, 3}, {q_col, s_col, s_col, w_col}, {250, 0.5, 2, 0.2});
  ASSERT_EQ(static_cast<int>(sc.x.size()), layout.NumVariables());
  for (int j = 0; j < layout.NumPoints(); ++j) {
    for (int c = 0; c < layout.nw(); ++c) {
      const double want = c == layout.sx() ? 0.01 : c == layout.wx() ? 0.001 : 1.0;
      EXPECT_DOUBLE_EQ(sc.x[layout.Var(j, c)], want) << "point " << j << ", column " << c;
    }
  }
  EXPECT_DOUBLE_EQ(sc.g[0], 0.4);
  EXPECT_DOUBLE_EQ(sc.g[1], 1.0);
  EXPECT_DOUBLE_EQ(sc.g[2], 0.5);
  EXPECT_DOUBLE_EQ(sc.g[3], 0.5);
  v.w_max = 0;  // a pinned rate keeps its own unit (no division by zero)
  EXPECT_DOUBLE_EQ(BoundScaling(layout, v, 4, {}, {}, {}).x[w_col], 1.0);
}

// The scaling changes the path, not the problem: where the optimum is resolved and found from
// the same start, both scalings end at it. w_max = 0 is the fixed-spring optimum; the slow coupled
// design (|λ̇| ≤ 50) was measured at the same 10.20012 m/s both ways on Fig. 10 at N = 100.
TEST_F(VsaTest, BoundScalingEndsAtTheSameResolvedOptimum) {
  const ThrowProblem fixed = Fig10Coarse(model_.get(), 30);
  const ThrowResult a = SolveThrow(fixed);
  ASSERT_TRUE(a.success()) << a.stats.status_name;
  ThrowProblem pinned = WithVsa(fixed, VsaKind::kCoupled, 0.5, 2, 0);
  pinned.bound_scaling = true;
  const ThrowResult b = SolveThrow(pinned);
  ASSERT_TRUE(b.success()) << b.stats.status_name;
  EXPECT_NEAR(b.stats.ee_speed, a.stats.ee_speed, 1e-6 * a.stats.ee_speed);

  ThrowProblem slow = WithVsa(fixed, VsaKind::kCoupled, 0.5, 2, 50);
  const ThrowResult own = SolveThrow(slow);
  slow.bound_scaling = true;
  const ThrowResult bounds = SolveThrow(slow);
  ASSERT_TRUE(own.success() && bounds.success()) << own.stats.status_name << ", " << bounds.stats.status_name;
  EXPECT_NEAR(bounds.stats.ee_speed, own.stats.ee_speed, 1e-6 * own.stats.ee_speed);
  EXPECT_NE(bounds.stats.iterations, own.stats.iterations);  // it did take another path
}

// E = ½ q̇ᵀM q̇ + V_g(q) + ½ δᵀK(s)δ at grid point j
double Energy(const mjModel* m, const VsaOcp& vsa, const Trajectory& traj, int j) {
  DataPtr d = MakeData(m);
  const Eigen::VectorXd x = traj.x.row(j).transpose();
  const Eigen::VectorXd theta = x.head(2), q = x.segment(2, 2), qd = x.segment(4, 2);
  const Eigen::MatrixXd M = MassMatrix(m, d.get(), q);
  double gravity = 0;  // V_g = −Σ_b m_b gᵀ x_com,b (MassMatrix ran the position stage at q)
  for (int b = 1; b < m->nbody; ++b) {
    for (int k = 0; k < 3; ++k) gravity -= m->body_mass[b] * m->opt.gravity[k] * d->xipos[3 * b + k];
  }
  const Eigen::VectorXd delta = theta - q;
  return 0.5 * qd.dot(M * qd) + gravity + 0.5 * delta.dot(vsa.K(x.data() + 6) * delta);
}

TEST_F(VsaTest, EnergyBalanceClosesWithTheStiffnessWork) {
  const ThrowProblem p = WithVsa(Fig10Coarse(model_.get(), 30), VsaKind::kCoupled, 0.5, 2, 200);
  const ThrowResult r = SolveThrow(p);
  ASSERT_TRUE(r.success()) << r.stats.status_name;
  const Trajectory& traj = r.trajectory;
  const StiffnessWork work = StiffnessWorkOf(*p.vsa, traj);
  const int last = static_cast<int>(traj.time.size()) - 1;
  const double dE = Energy(model_.get(), *p.vsa, traj, last) - Energy(model_.get(), *p.vsa, traj, 0);
  // the stiffness varies on the optimum, and its mechanism does work worth resolving
  EXPECT_GT((traj.x.col(6).array() - 50).abs().maxCoeff(), 1.0);
  EXPECT_GT(std::abs(work.W_stiffness), 1e-3 * std::abs(dE)) << work.W_stiffness << " of " << dE;
  // closes to the transcription's accuracy: Simpson's rule of the powers on the N = 30 grid.
  // Measured: ΔE = 163.87 J, W_motor = 141.61 J, W_stiffness = 22.51 J, gap 0.25 J (1.5e-3);
  // 1e-2 leaves room for the grid, and is 9 times below W_stiffness: leaving it out fails
  const double gap = std::abs(dE - work.W_motor - work.W_stiffness);
  EXPECT_LT(gap, 1e-2 * std::abs(dE)) << "dE " << dE << " W_motor " << work.W_motor << " W_stiffness " << work.W_stiffness;
  // s(t) keeps [s_min, s_max] between the points: the cubic with slopes w (stiffness_shape.h)
  const double h = p.T / p.N;
  double s_lo = 1e9, s_hi = -1e9;
  for (int k = 0; k < p.N; ++k) {
    const double sa = traj.x(2 * k, 6), sb = traj.x(2 * k + 2, 6), wa = traj.u(2 * k, 2), wb = traj.u(2 * k + 2, 2);
    for (int i = 0; i <= 50; ++i) {
      const double t = i / 50.0;  // Bernstein form of the cubic Hermite
      const double c1 = sa + h / 3 * wa, c2 = sb - h / 3 * wb;
      const double s = sa * (1 - t) * (1 - t) * (1 - t) + 3 * c1 * t * (1 - t) * (1 - t) + 3 * c2 * t * t * (1 - t) + sb * t * t * t;
      s_lo = std::min(s_lo, s);
      s_hi = std::max(s_hi, s);
    }
  }
  // 1e-7: Ipopt's relaxed bounds
  EXPECT_GE(s_lo, 25 * (1 - 1e-7));
  EXPECT_LE(s_hi, 100 * (1 + 1e-7));
  EXPECT_LE(traj.u.col(2).cwiseAbs().maxCoeff(), 200 * (1 + 1e-7));
}

}  // namespace
}  // namespace xstiff::test

namespace xstiff::test {
namespace {

// optimal_control.refine (ocp/refine_throw.h): the interpolant carried to a grid twice as fine
// passes through the coarse grid's own points (every second fine point is a coarse one), and the
// refined solve from it ends where the coarse optimum is, to the finer transcription's change.
TEST_F(VsaTest, RefinementStartsOnTheCoarseOptimumAndEndsNearIt) {
  const ThrowProblem p = WithVsa(Fig10Coarse(model_.get(), 20), VsaKind::kCoupled, 0.5, 2.0, 200);
  const ThrowResult coarse = SolveThrow(p);
  ASSERT_TRUE(coarse.stats.success);
  const Trajectory fine = InterpolatedTrajectory(p, coarse.trajectory, 40);
  ASSERT_EQ(fine.x.rows(), 81);
  for (int k = 0; k < coarse.trajectory.x.rows(); ++k) {
    // to the collocation's defects: θ and s are θ_a + ∫u and s_a + ∫w over the interval, which
    // meet the stored points as the defects let them (measured 7e-7 here; Ipopt's tol 1e-8 is on
    // the scaled problem)
    const double tol = 1e-5;
    EXPECT_LT((fine.x.row(2 * k) - coarse.trajectory.x.row(k)).cwiseAbs().maxCoeff(), tol) << k;
    EXPECT_LT((fine.u.row(2 * k) - coarse.trajectory.u.row(k)).cwiseAbs().maxCoeff(), 1e-9) << k;
  }
  const ThrowResult refined = RefineThrow(p, coarse, 40);
  ASSERT_TRUE(refined.stats.success) << refined.stats.status_name;
  EXPECT_EQ(refined.trajectory.x.rows(), 81);
  EXPECT_EQ(refined.starts.size(), coarse.starts.size());  // the multistart's, for its metrics
  // HS at N = 20 vs 40 on a bang-bang throw: the optimum moves by the transcription's error
  // (measured below 1 %), not to another local optimum
  EXPECT_NEAR(refined.stats.ee_speed, coarse.stats.ee_speed, 0.05 * coarse.stats.ee_speed);
}

}  // namespace
}  // namespace xstiff::test
