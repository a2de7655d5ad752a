#include "ocp/motor_rate_shape.h"

namespace xstiff {

void MotorRateShapeValues(const HermiteSimpsonLayout& L, double h, const MotorRow& row, const double* z, double* c) {
  const int n = L.n;
  for (int k = 0; k < L.N; ++k) {
    for (int side = 0; side < 2; ++side) {
      // c⁺ at the interval's start (point 2k), c⁻ at its end (point 2k + 2)
      const double* w = z + L.Var(2 * k + 2 * side, 0);
      const Eigen::VectorXd theta_acc = MotorAcceleration(row, w, w + n, w + 4 * n);
      const double sign = side == 0 ? 1.0 : -1.0;
      for (int i = 0; i < n; ++i) c[k * 2 * n + side * n + i] = w[3 * n + i] + sign * h / 3 * theta_acc[i];
    }
  }
}

void MotorRateShapeJacobian(const HermiteSimpsonLayout& L, double h, const MotorRow& row, int first_row, int* iRow,
                            int* jCol, double* values) {
  const int n = L.n;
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
      const int j = 2 * k + 2 * side;
      const double sign = side == 0 ? 1.0 : -1.0;
      for (int i = 0; i < n; ++i) {
        const int r = first_row + k * 2 * n + side * n + i;
        emit(r, L.Var(j, 3 * n + i), 1.0);
        // ∂θ̈_i/∂[θ, q, τ] (motor_dynamics.h), τ at columns 4n…5n of the point
        for (int c = 0; c < 3 * n; ++c) {
          emit(r, L.Var(j, c < 2 * n ? c : 4 * n + c - 2 * n), sign * h / 3 * row.jacobian(i, c));
        }
      }
    }
  }
}

}  // namespace xstiff
