// Recording the rigid-body functions on tapes, and their derivatives (see taped_acceleration.h).
#include "ocp/taped_acceleration.h"

#include "common/errors.h"
#include "dynamics/tree_dynamics.h"

namespace xstiff {

TapedAcceleration::TapedAcceleration(const KinematicTree& tree, const Eigen::MatrixXd& K) : n_(tree.n) {
  XSTIFF_CHECK(K.rows() == n_ && K.cols() == n_);
  Record(tree, &K, {});
}

TapedAcceleration::TapedAcceleration(const KinematicTree& tree, const std::vector<Eigen::MatrixXd>& basis)
    : n_(tree.n), ns_(static_cast<int>(basis.size())) {
  for (const Eigen::MatrixXd& Kj : basis) XSTIFF_CHECK(Kj.rows() == n_ && Kj.cols() == n_);
  Record(tree, nullptr, basis);
}

void TapedAcceleration::Record(const KinematicTree& tree, const Eigen::MatrixXd* K_const,
                               const std::vector<Eigen::MatrixXd>& basis) {
  const int n = n_;
  {
    ExpressionTape::RecordingScope scope(tape_);
    VectorX<Traced> theta(n), q(n), qd(n), s(ns_);
    for (int i = 0; i < n; ++i) {
      theta[i] = tape_.Input(i);
      q[i] = tape_.Input(n + i);
      qd[i] = tape_.Input(2 * n + i);
    }
    for (int j = 0; j < ns_; ++j) s[j] = tape_.Input(3 * n + j);
    // K(i, k): the constant, or Σ_j s_j K_j(i, k) (K_j's zeros fold away)
    auto K = [&](int i, int k) {
      if (K_const) return Traced((*K_const)(i, k));
      Traced sum(0.0);
      for (int j = 0; j < ns_; ++j) sum += s[j] * Traced(basis[j](i, k));
      return sum;
    };
    const TreePose<Traced> pose = PoseTree<Traced>(tree, q.data());
    const MatrixX<Traced> M = TreeMassMatrix<Traced>(tree, pose);
    VectorX<Traced> r = TreeBias<Traced>(tree, pose, qd.data());
    for (int i = 0; i < n; ++i) {
      r[i] = -r[i];
      for (int j = 0; j < n; ++j) r[i] -= K(i, j) * (q[j] - theta[j]);  // K's zeros fold away
    }
    const VectorX<Traced> acc = SolveSymmetric<Traced>(M, r);
    tape_.SetOutputs(std::vector<Traced>(acc.data(), acc.data() + n));
  }
  for (int d = n; d < 3 * n + ns_; ++d) directions_.push_back(d);  // q, q̇ (and s)
}

void TapedAcceleration::Value(const double* x, Eigen::VectorXd& a, TapeWork& work) const {
  a.resize(n_);
  tape_.Forward(x, a.data(), work);
}

void TapedAcceleration::Jacobian(const double* x, Eigen::VectorXd& a, Eigen::MatrixXd& A, TapeWork& work) const {
  a.resize(n_);
  tape_.Jacobian(x, a.data(), A, work);
}

void TapedAcceleration::Hessian(const double* x, const double* mu, Eigen::MatrixXd& H, TapeWork& work) const {
  const int n = n_, nh = 3 * n_ + ns_, nd = nh - n;
  Eigen::MatrixXd& columns = work.columns;  // (nh x nd) along q, q̇ (and s)
  tape_.Hessian(x, mu, directions_, columns, work);
  H.setZero(nh, nh);
  H.rightCols(nd) = columns;
  H.block(n, 0, nd, n) = columns.topRows(n).transpose();  // θ's column by symmetry (θθ = 0)
  // the [q, q̇, s] block is symmetric to round-off; make it exactly so, as Ipopt reads one triangle
  for (int i = n; i < nh; ++i) {
    for (int j = n; j < i; ++j) H(i, j) = H(j, i) = 0.5 * (H(i, j) + H(j, i));
  }
}

TapedSiteVelocity::TapedSiteVelocity(const KinematicTree& tree) {
  const int n = tree.n;
  ExpressionTape::RecordingScope scope(tape_);
  VectorX<Traced> q(n), qd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = tape_.Input(i);
    qd[i] = tape_.Input(n + i);
  }
  const TreePose<Traced> pose = PoseTree<Traced>(tree, q.data());
  const Vector3<Traced> v = TreeSiteVelocity<Traced>(tree, pose, qd.data());
  tape_.SetOutputs({v[0], v[1], v[2]});
}

void TapedSiteVelocity::Jacobian(const double* y, Eigen::Vector3d& v, Eigen::MatrixXd& jacobian,
                                 TapeWork& work) const {
  tape_.Jacobian(y, v.data(), jacobian, work);
}

}  // namespace xstiff
