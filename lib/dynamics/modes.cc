#include "dynamics/modes.h"

#include <cmath>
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

}  // namespace xstiff
