#include "stiffness/stiffness_check.h"

#include <sstream>

#include "common/errors.h"

namespace xstiff {

double MinEigenvalue(const Eigen::MatrixXd& A) {
  if (A.size() == 0) return 0;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(A, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().minCoeff();
}

std::vector<std::string> CheckStiffness(const Eigen::MatrixXd& K, const Eigen::MatrixXd& G, bool allow_indefinite) {
  std::vector<std::string> warnings;
  if (!K.allFinite()) throw InputError("stiffness matrix K has non-finite entries");
  const double scale = std::max(K.cwiseAbs().maxCoeff(), 1e-300);
  const double asymmetry = (K - K.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * scale) {
    std::ostringstream s;
    s << "stiffness matrix K is not symmetric (max |K - Kᵀ| = " << asymmetry
      << "); a spring potential needs K = Kᵀ";
    throw InputError(s.str());
  }
  const double k_min = MinEigenvalue(K);
  if (k_min > 0) return warnings;
  std::ostringstream s;
  s << "stiffness matrix K is not positive definite (smallest eigenvalue " << k_min << " N·m/rad)";
  if (!allow_indefinite) {
    throw InputError(s.str() + "; set stiffness.allow_indefinite: true to accept it when K + G is positive definite");
  }
  const double total_min = MinEigenvalue(K + G);
  if (!(total_min > 0)) {
    std::ostringstream t;
    t << s.str() << " and neither is the total linearised stiffness K + G (smallest eigenvalue " << total_min
      << "): the equilibrium is unstable";
    throw InputError(t.str());
  }
  warnings.push_back(s.str() +
                     ": no passive spring can realise it, only a controller; K + G is positive definite, so the "
                     "equilibrium is stable");
  return warnings;
}

}  // namespace xstiff
