// Principal component analysis of a path: directedness and alignment.

#include "metrics/directedness.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace xstiff {
namespace {

// a path whose largest principal spread is below this fraction of its magnitude is still
constexpr double kStillRelTol = 1e-12;

// validate user input; throws with what was wrong and how to fix it
void CheckPath(const Eigen::Ref<const Eigen::MatrixXd>& path, const char* caller,
               Eigen::Index min_samples, Eigen::Index min_dims) {
  if (path.rows() < min_samples) {
    throw std::invalid_argument(std::string(caller) + ": got " +
                                std::to_string(path.rows()) + " samples (rows), need at least " +
                                std::to_string(min_samples) + "; record a longer path");
  }
  if (path.cols() < min_dims) {
    throw std::invalid_argument(std::string(caller) + ": got " +
                                std::to_string(path.cols()) + " dims (columns), need at least " +
                                std::to_string(min_dims) +
                                "; pass samples as rows and coordinates as columns");
  }
  if (!path.allFinite()) {
    throw std::invalid_argument(std::string(caller) +
                                ": path contains NaN or Inf; check the simulation for divergence");
  }
}

// true when the path's largest variance is rounding noise relative to its coordinates
bool IsStill(const PrincipalAxes& pca, const Eigen::Ref<const Eigen::MatrixXd>& path) {
  const double scale = kStillRelTol * path.cwiseAbs().maxCoeff();
  return pca.variances(0) <= scale * scale;
}

}  // namespace

PrincipalAxes PrincipalComponents(const Eigen::Ref<const Eigen::MatrixXd>& path) {
  CheckPath(path, "PrincipalComponents", 2, 1);
  const Eigen::Index n = path.rows();
  const Eigen::Index d = path.cols();

  // sample covariance of the centred samples
  const Eigen::RowVectorXd mean = path.colwise().mean();
  const Eigen::MatrixXd centered = path.rowwise() - mean;
  const Eigen::MatrixXd covariance =
      (centered.transpose() * centered) / static_cast<double>(n - 1);

  // Eigen returns ascending eigenvalues; reverse to descending
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  PrincipalAxes pca;
  pca.variances.resize(d);
  pca.axes.resize(d, d);
  for (Eigen::Index i = 0; i < d; ++i) {
    pca.variances(i) = std::max(0.0, solver.eigenvalues()(d - 1 - i));
    Eigen::VectorXd axis = solver.eigenvectors().col(d - 1 - i).normalized();

    // sign convention: largest-magnitude component positive
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis(largest) < 0) axis = -axis;
    pca.axes.col(i) = axis;
  }
  return pca;
}

double Directedness(const Eigen::Ref<const Eigen::MatrixXd>& path) {
  CheckPath(path, "Directedness", kMinDirectednessSamples, 2);
  const PrincipalAxes pca = PrincipalComponents(path);

  // a path that never moves is trivially directed (documented choice, never NaN)
  if (IsStill(pca, path)) return 0;
  return std::clamp(pca.variances(1) / pca.variances(0), 0.0, 1.0);
}

double AlignmentWith(const Eigen::Ref<const Eigen::MatrixXd>& path,
                     const Eigen::Ref<const Eigen::VectorXd>& direction) {
  CheckPath(path, "AlignmentWith", 2, 1);
  if (direction.size() != path.cols()) {
    throw std::invalid_argument("AlignmentWith: direction has " +
                                std::to_string(direction.size()) + " entries but the path has " +
                                std::to_string(path.cols()) + " dims; give one per column");
  }
  const double norm = direction.norm();
  if (!(norm > 0) || !std::isfinite(norm)) {
    throw std::invalid_argument(
        "AlignmentWith: direction must be non-zero and finite; pass e.g. the push direction");
  }
  const PrincipalAxes pca = PrincipalComponents(path);

  // no motion, no axis: not aligned with anything
  if (IsStill(pca, path)) return 0;
  return std::clamp(std::abs(pca.axes.col(0).dot(direction)) / norm, 0.0, 1.0);
}

}  // namespace xstiff
