#include "metrics/principal_plane.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <mujoco/mujoco.h>

namespace xstiff {

PrincipalPlane FitPrincipalPlane(const double* points, size_t n) {
  PrincipalPlane plane;
  if (n == 0) return plane;
  for (size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 3; ++i) plane.mean[i] += points[3 * k + i] / n;
  }
  double cov[9] = {0};
  for (size_t k = 0; k < n; ++k) {
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = points[3 * k + i] - plane.mean[i];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) cov[3 * i + j] += d[i] * d[j] / n;
    }
  }

  // mju_eig3: eigenvectors are the columns of eigvec
  double eigval[3], eigvec[9], quat[4];
  mju_eig3(eigval, eigvec, quat, cov);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return eigval[a] > eigval[b]; });
  for (int r = 0; r < 3; ++r) {
    const int c = order[r];
    plane.variance[r] = std::max(0.0, eigval[c]);
    int largest = 0;
    for (int i = 0; i < 3; ++i) {
      plane.axis[r][i] = eigvec[3 * i + c];
      if (std::fabs(plane.axis[r][i]) > std::fabs(plane.axis[r][largest]) + 1e-12) largest = i;
    }
    if (plane.axis[r][largest] < 0) {
      for (int i = 0; i < 3; ++i) plane.axis[r][i] = -plane.axis[r][i];
    }
  }
  return plane;
}

std::vector<double> ProjectToPlane(const PrincipalPlane& plane, const double* points, size_t n) {
  std::vector<double> uv(2 * n);
  for (size_t k = 0; k < n; ++k) {
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = points[3 * k + i] - plane.mean[i];
    uv[2 * k] = mju_dot3(d, plane.axis[0]);
    uv[2 * k + 1] = mju_dot3(d, plane.axis[1]);
  }
  return uv;
}

}  // namespace xstiff
