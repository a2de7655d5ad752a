#include "metrics/ellipse_fit.h"

#include <cmath>
#include <stdexcept>

#include "metrics/directedness.h"

namespace xstiff {

EllipseFit FitPlanarEllipse(const Eigen::Ref<const Eigen::MatrixXd>& path) {
  if (path.rows() < 5 || path.cols() != 3) throw std::invalid_argument("FitPlanarEllipse: need >= 5 samples of 3-D points");
  const PrincipalAxes pca = PrincipalComponents(path);
  const Eigen::RowVectorXd mean = path.colwise().mean();
  const Eigen::MatrixXd centred = path.rowwise() - mean;
  const Eigen::VectorXd u = centred * pca.axes.col(0), v = centred * pca.axes.col(1);

  // A u² + B uv + C v² = 1 in least squares (complete orthogonal decomposition: a flat path
  // makes the v columns vanish, and the fit must still return, not divide by zero)
  Eigen::MatrixXd design(path.rows(), 3);
  design.col(0) = u.array().square();
  design.col(1) = (u.array() * v.array()).matrix();
  design.col(2) = v.array().square();
  const Eigen::Vector3d abc = design.completeOrthogonalDecomposition().solve(Eigen::VectorXd::Ones(path.rows()));
  Eigen::Matrix2d Q;
  Q << abc[0], 0.5 * abc[1], 0.5 * abc[1], abc[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Q);
  EllipseFit fit;
  if (!(eig.eigenvalues()[0] > 0)) return fit;  // not an ellipse
  fit.semi_major = 1 / std::sqrt(eig.eigenvalues()[0]);
  fit.semi_minor = 1 / std::sqrt(eig.eigenvalues()[1]);
  double sum = 0;
  for (Eigen::Index k = 0; k < path.rows(); ++k) {
    const Eigen::Vector2d p(u[k], v[k]);
    const double rho = std::sqrt(p.dot(Q * p));
    sum += (rho - 1) * (rho - 1);
  }
  fit.residual = std::sqrt(sum / static_cast<double>(path.rows()));
  return fit;
}

}  // namespace xstiff
