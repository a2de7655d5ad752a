#include "ocp/control_shape.h"

namespace xstiff {

void ControlShapeValues(const HermiteSimpsonLayout& L, const double* z, double* c) {
  const int n = L.nu();
  for (int k = 0; k < L.N; ++k) {
    for (int i = 0; i < n; ++i) {
      const double ua = z[L.Var(2 * k, L.nx() + i)], um = z[L.Var(2 * k + 1, L.nx() + i)],
                   ub = z[L.Var(2 * k + 2, L.nx() + i)];
      c[k * n + i] = 2 * um - 0.5 * (ua + ub);
    }
  }
}

void ControlShapeJacobian(const HermiteSimpsonLayout& L, int first_row, int* iRow, int* jCol, double* values) {
  const int n = L.nu();
  int e = 0;
  for (int k = 0; k < L.N; ++k) {
    for (int i = 0; i < n; ++i) {
      const int row = first_row + k * n + i;
      const int cols[3] = {L.Var(2 * k, L.nx() + i), L.Var(2 * k + 1, L.nx() + i), L.Var(2 * k + 2, L.nx() + i)};
      const double vals[3] = {-0.5, 2.0, -0.5};
      for (int t = 0; t < 3; ++t, ++e) {
        if (iRow) {
          iRow[e] = row;
          jCol[e] = cols[t];
        }
        if (values) values[e] = vals[t];
      }
    }
  }
}

}  // namespace xstiff
