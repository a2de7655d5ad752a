#include "ocp/stiffness_shape.h"

namespace xstiff {

void StiffnessShapeValues(const HermiteSimpsonLayout& L, double h, const double* z, double* c) {
  const int ns = L.ns;
  for (int k = 0; k < L.N; ++k) {
    for (int side = 0; side < 2; ++side) {
      // c⁺ at the interval's start (point 2k), c⁻ at its end (point 2k + 2)
      const double* w = z + L.Var(2 * k + 2 * side, 0);
      const double sign = side == 0 ? 1.0 : -1.0;
      for (int j = 0; j < ns; ++j) c[k * 2 * ns + side * ns + j] = w[L.sx() + j] + sign * h / 3 * w[L.wx() + j];
    }
  }
}

void StiffnessShapeJacobian(const HermiteSimpsonLayout& L, double h, int first_row, int* iRow, int* jCol,
                            double* values) {
  const int ns = L.ns;
  int e = 0;
  auto emit = [&](int r, int col, double v) {
    if (iRow) {
      iRow[e] = r;
      jCol[e] = col;
    }
    if (values) values[e] = v;
    ++e;
  };
  for (int k = 0; k < L.N; ++k) {
    for (int side = 0; side < 2; ++side) {
      const int point = 2 * k + 2 * side;
      const double sign = side == 0 ? 1.0 : -1.0;
      for (int j = 0; j < ns; ++j) {
        const int r = first_row + k * 2 * ns + side * ns + j;
        emit(r, L.Var(point, L.sx() + j), 1.0);
        emit(r, L.Var(point, L.wx() + j), sign * h / 3);
      }
    }
  }
}

}  // namespace xstiff
