#include "stiffness/vsa_family.h"

namespace xstiff {

VsaFamily MakeVsaFamily(VsaKind kind, const Eigen::MatrixXd& M_q0, const Eigen::MatrixXd& K) {
  const Eigen::Index n = K.rows();
  VsaFamily f;
  switch (kind) {
    case VsaKind::kCoupled: f.basis = {M_q0}; break;
    case VsaKind::kUncoupledCommon: f.basis = {Eigen::MatrixXd::Identity(n, n)}; break;
    case VsaKind::kUncoupledEach:
      for (Eigen::Index j = 0; j < n; ++j) {
        Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, n);
        e(j, j) = 1;
        f.basis.push_back(e);
      }
      break;
  }
  // least squares over the Frobenius inner product: G s0 = b, G_ij = <K_i, K_j>, b_i = <K_i, K>
  const Eigen::Index ns = static_cast<Eigen::Index>(f.basis.size());
  Eigen::MatrixXd G(ns, ns);
  Eigen::VectorXd b(ns);
  for (Eigen::Index i = 0; i < ns; ++i) {
    b[i] = f.basis[i].cwiseProduct(K).sum();
    for (Eigen::Index j = 0; j < ns; ++j) G(i, j) = f.basis[i].cwiseProduct(f.basis[j]).sum();
  }
  f.s0 = G.ldlt().solve(b);
  Eigen::MatrixXd fit = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < ns; ++j) fit += f.s0[j] * f.basis[j];
  f.residual = (fit - K).norm() / K.norm();
  return f;
}

}  // namespace xstiff
