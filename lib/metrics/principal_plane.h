// The plane a 3D path mostly lies in (Fig. 3-6 show the end-effector path in it).
//
// Principal component analysis of the points: the covariance's two largest eigenvectors
// span the plane, the third is its normal. The variance ratio var[1] / var[0] says how
// straight the path is (e.g. 0.0003 for the coupled push, 0.086 uncoupled).
#pragma once

#include <cstddef>
#include <vector>

namespace xstiff {

struct PrincipalPlane {
  double mean[3] = {0, 0, 0};      // m
  double axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // unit rows, by falling variance
  double variance[3] = {0, 0, 0};  // m^2, falling
};

// PCA of points (n x 3). Each axis's sign is fixed so its largest component is positive:
// the same path gives the same picture run after run.
PrincipalPlane FitPrincipalPlane(const double* points, size_t n);

// Coordinates (u, v) of each point in the plane: (n x 2), m.
std::vector<double> ProjectToPlane(const PrincipalPlane& plane, const double* points, size_t n);

}  // namespace xstiff
