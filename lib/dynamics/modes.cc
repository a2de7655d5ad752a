#include "dynamics/modes.h"

#include <cmath>
#include <algorithm>
#include <limits>

#include "common/errors.h"

namespace xstiff {

Modes SolveModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  if (K.rows() != K.cols() || M.rows() != M.cols() || K.rows() != M.rows()) {
    throw InputError("modes: K and M must be square and of the same size");
  }
  // a model without a hinge or slide joint is refused at load (model/model_validation.h); an
  // empty problem here is a caller's bug, and Eigen's solver would read past empty storage
  XSTIFF_CHECK(K.rows() > 0);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) throw InputError("modes: M is not positive definite");
  Modes modes;
  modes.lambda = solver.eigenvalues();
  modes.zeta = solver.eigenvectors();  // Eigen normalises them so that ζᵀ M ζ = 1
  modes.omega.resize(modes.lambda.size());
  for (int i = 0; i < modes.lambda.size(); ++i) {
    modes.omega[i] = modes.lambda[i] >= 0 ? std::sqrt(modes.lambda[i]) : std::numeric_limits<double>::quiet_NaN();
  }
  return modes;
}

double FrequencySpread(const Modes& modes) {
  XSTIFF_CHECK(modes.omega.size() > 0);
  if (!modes.omega.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const double lo = modes.omega.minCoeff(), hi = modes.omega.maxCoeff();
  if (hi == lo) return 0;
  return (hi - lo) / modes.omega.mean();
}

SubsetModes SolveSubsetModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, const std::vector<int>& a,
                             const Eigen::MatrixXd& G) {
  const int nv = static_cast<int>(M.rows()), na = static_cast<int>(a.size());
  XSTIFF_CHECK(M.cols() == nv && K.rows() == na && K.cols() == na && na > 0);
  XSTIFF_CHECK(G.size() == 0 || (G.rows() == nv && G.cols() == nv));
  std::vector<bool> in_a(nv, false);
  for (int i : a) {
    XSTIFF_CHECK(i >= 0 && i < nv && !in_a[i]);
    in_a[i] = true;
  }
  std::vector<int> b;
  for (int j = 0; j < nv; ++j) {
    if (!in_a[j]) b.push_back(j);
  }
  const int nb = static_cast<int>(b.size());
  // the blocks M_aa, M_ab, M_bb and G_aa
  Eigen::MatrixXd M_aa(na, na), M_ab(na, nb), M_bb(nb, nb), G_aa = Eigen::MatrixXd::Zero(na, na);
  for (int r = 0; r < na; ++r) {
    for (int c = 0; c < na; ++c) {
      M_aa(r, c) = M(a[r], a[c]);
      if (G.size()) G_aa(r, c) = G(a[r], a[c]);
    }
    for (int c = 0; c < nb; ++c) M_ab(r, c) = M(a[r], b[c]);
  }
  for (int r = 0; r < nb; ++r) {
    for (int c = 0; c < nb; ++c) M_bb(r, c) = M(b[r], b[c]);
  }

  SubsetModes out;
  out.held = SolveModes(K + G_aa, M_aa);
  out.S = M_aa;
  if (nb > 0) {
    const Eigen::LLT<Eigen::MatrixXd> llt(M_bb);
    if (llt.info() != Eigen::Success) throw InputError("modes: M is not positive definite");
    out.S -= M_ab * llt.solve(M_ab.transpose());
    out.S = 0.5 * (out.S + out.S.transpose());  // symmetric to round-off, as the solver needs
  }
  if (G.size() == 0) {
    out.free = SolveModes(K, out.S);
  } else {
    // gravity gives b a stiffness of its own: the whole system
    Eigen::MatrixXd K_full = G;
    for (int r = 0; r < na; ++r) {
      for (int c = 0; c < na; ++c) K_full(a[r], a[c]) += K(r, c);
    }
    out.free = SolveModes(0.5 * (K_full + K_full.transpose()), M);
    out.free_every_dof = true;
  }
  for (int r = 0; r < na; ++r) {
    for (int c = 0; c < nb; ++c) {
      const double rel = std::abs(M_ab(r, c)) / std::sqrt(M_aa(r, r) * M_bb(c, c));
      if (out.coupling_b < 0 || rel > out.coupling) {
        out.coupling = rel;
        out.coupling_a = a[r];
        out.coupling_b = b[c];
      }
    }
  }
  return out;
}

}  // namespace xstiff
