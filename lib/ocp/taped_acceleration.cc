// Recording the rigid-body functions on tapes, and their derivatives (see taped_acceleration.h).
#include "ocp/taped_acceleration.h"

#include "common/errors.h"
#include "dynamics/tree_dynamics.h"

namespace xstiff {

TapedAcceleration::TapedAcceleration(const KinematicTree& tree, const Eigen::MatrixXd& K) : n_(tree.n) {
  const int n = n_;
  XSTIFF_CHECK(K.rows() == n && K.cols() == n);
  {
    ExpressionTape::RecordingScope scope(tape_);
    VectorX<Traced> theta(n), q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      theta[i] = tape_.Input(i);
      q[i] = tape_.Input(n + i);
      qd[i] = tape_.Input(2 * n + i);
    }
    const TreePose<Traced> pose = PoseTree<Traced>(tree, q.data());
    const MatrixX<Traced> M = TreeMassMatrix<Traced>(tree, pose);
    VectorX<Traced> r = TreeBias<Traced>(tree, pose, qd.data());
    for (int i = 0; i < n; ++i) {
      r[i] = -r[i];
      for (int j = 0; j < n; ++j) r[i] -= Traced(K(i, j)) * (q[j] - theta[j]);  // K's zeros fold away
    }
    const VectorX<Traced> acc = SolveSymmetric<Traced>(M, r);
    tape_.SetOutputs(std::vector<Traced>(acc.data(), acc.data() + n));
  }
  for (int d = n; d < 3 * n; ++d) directions_.push_back(d);
}

void TapedAcceleration::Jacobian(const double* x, Eigen::VectorXd& a, Eigen::MatrixXd& A, TapeWork& work) const {
  a.resize(n_);
  tape_.Jacobian(x, a.data(), A, work);
}

void TapedAcceleration::Hessian(const double* x, const double* mu, Eigen::MatrixXd& H, TapeWork& work) const {
  const int n = n_;
  Eigen::MatrixXd& columns = work.columns;  // (3n x 2n) along q and q̇
  tape_.Hessian(x, mu, directions_, columns, work);
  H.setZero(3 * n, 3 * n);
  H.rightCols(2 * n) = columns;
  H.block(n, 0, 2 * n, n) = columns.topRows(n).transpose();
  // the [q, q̇] block is symmetric to round-off; make it exactly so, as Ipopt reads one triangle
  for (int i = n; i < 3 * n; ++i) {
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
