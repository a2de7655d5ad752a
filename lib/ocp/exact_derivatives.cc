// Forward-mode automatic differentiation of tree_dynamics.h (see exact_derivatives.h).
// The dual numbers carry exactly 2n directions, [q, q̇], as fixed-size vectors (one
// instantiation per joint count up to kMaxExactJoints): a dynamic or over-sized direction
// vector made the Jacobian five times slower than MuJoCo's finite differences (measured,
// bench/ocp_bench.cc). a is affine in θ, so ∂a/∂θ = M⁻¹K needs no directions of its own.
// First order only: nested duals for the Hessian were exact but 7-9x slower per point than
// second differences on MuJoCo, and their eight instantiations took over ten minutes to
// compile under the sanitizers, past the CI budget; they were removed.
#include "ocp/exact_derivatives.h"

#include <unsupported/Eigen/AutoDiff>

#include "common/errors.h"
#include "dynamics/tree_dynamics.h"

namespace xstiff {
namespace {

template <int D>
struct Duals {
  using Directions = Eigen::Matrix<double, D, 1>;
  using Dual = Eigen::AutoDiffScalar<Directions>;  // value + gradient

  static Dual Seed(double value, int i) { return Dual(value, D, i); }
};

// r = −h − K(q − θ) and M at q, q̇ for any scalar type
template <typename T>
void Terms(const KinematicTree& tree, const Eigen::MatrixXd& K, const double* theta, const VectorX<T>& q,
           const VectorX<T>& qd, MatrixX<T>& M, VectorX<T>& r) {
  const TreePose<T> pose = PoseTree<T>(tree, q.data());
  M = TreeMassMatrix<T>(tree, pose);
  r = -TreeBias<T>(tree, pose, qd.data());
  for (int i = 0; i < tree.n; ++i) {
    for (int j = 0; j < tree.n; ++j) r[i] -= K(i, j) * (q[j] - theta[j]);
  }
}

template <int n>
struct Kernels {
  static constexpr int D = 2 * n;
  using Dual = typename Duals<D>::Dual;

  static void Jacobian(const KinematicTree& tree, const Eigen::MatrixXd& K, const double* x, Eigen::VectorXd& a,
                       Eigen::MatrixXd& A) {
    VectorX<Dual> q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = Duals<D>::Seed(x[n + i], i);
      qd[i] = Duals<D>::Seed(x[2 * n + i], n + i);
    }
    MatrixX<Dual> M;
    VectorX<Dual> r;
    Terms<Dual>(tree, K, x, q, qd, M, r);
    const VectorX<Dual> acc = SolveSymmetric<Dual>(M, r);
    Eigen::MatrixXd M_value(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) M_value(i, j) = M(i, j).value();
    }
    a.resize(n);
    A.resize(n, 3 * n);
    A.leftCols(n) = M_value.llt().solve(K);  // ∂a/∂θ = M⁻¹K
    for (int i = 0; i < n; ++i) {
      a[i] = acc[i].value();
      A.block(i, n, 1, 2 * n) = acc[i].derivatives().transpose();
    }
  }

  static SiteVelocityDerivatives Site(const KinematicTree& tree, const double* q_in, const double* qd_in) {
    VectorX<Dual> q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = Duals<D>::Seed(q_in[i], i);
      qd[i] = Duals<D>::Seed(qd_in[i], n + i);
    }
    const TreePose<Dual> pose = PoseTree<Dual>(tree, q.data());
    const Vector3<Dual> v = TreeSiteVelocity<Dual>(tree, pose, qd.data());
    SiteVelocityDerivatives out;
    out.jacobian.resize(3, D);
    for (int k = 0; k < 3; ++k) {
      out.v[k] = v[k].value();
      out.jacobian.row(k) = v[k].derivatives().transpose();
    }
    return out;
  }
};

// calls F<n>::run(args...) for the tree's joint count
template <template <int> class F, typename... Args>
auto ForJoints(int n, Args&&... args) {
  XSTIFF_CHECK(n >= 1 && n <= kMaxExactJoints);
  switch (n) {
    case 1: return F<1>::Run(args...);
    case 2: return F<2>::Run(args...);
    case 3: return F<3>::Run(args...);
    case 4: return F<4>::Run(args...);
    case 5: return F<5>::Run(args...);
    case 6: return F<6>::Run(args...);
    case 7: return F<7>::Run(args...);
    default: return F<8>::Run(args...);
  }
}

template <int n>
struct RunJacobian {
  template <typename... Args>
  static void Run(Args&&... args) { Kernels<n>::Jacobian(args...); }
};
template <int n>
struct RunSite {
  template <typename... Args>
  static SiteVelocityDerivatives Run(Args&&... args) { return Kernels<n>::Site(args...); }
};

}  // namespace

static_assert(kMaxExactJoints == 8, "ForJoints instantiates 1..8");

void ExactAccelerationJacobian(const KinematicTree& tree, const Eigen::MatrixXd& K, const double* x,
                               Eigen::VectorXd& a, Eigen::MatrixXd& A) {
  ForJoints<RunJacobian>(tree.n, tree, K, x, a, A);
}

SiteVelocityDerivatives ExactSiteVelocity(const KinematicTree& tree, const double* q, const double* qd) {
  return ForJoints<RunSite>(tree.n, tree, q, qd);
}

}  // namespace xstiff
