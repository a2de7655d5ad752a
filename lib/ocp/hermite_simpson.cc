// Hermite–Simpson defects and their sparse derivatives, written in the layout of the header.
#include "ocp/hermite_simpson.h"

#include "common/errors.h"

namespace xstiff {

namespace {

// coefficients of x and f of the three points (a, m, b) of an interval in each defect
struct DefectCoefficients {
  double cx[3];
  double cf[3];
};

DefectCoefficients Simpson(double h) { return {{-1, 0, 1}, {-h / 6, -4 * h / 6, -h / 6}}; }
DefectCoefficients Hermite(double h) { return {{-0.5, 1, -0.5}, {-h / 8, 0, h / 8}}; }

// Hessian entry (r, c), r ≥ c, of a point's [θ, q, q̇, s] block is structurally nonzero
bool HessianEntry(int n, int r, int c) {
  const bool r_theta = r < n, c_theta = c < n;
  if (r >= 3 * n) return c < 2 * n;  // s: only sθ and sq (a is linear in s, q̇-free in K(s)(q − θ))
  const bool r_qd = r >= 2 * n, c_qd = c >= 2 * n;
  if (r_theta && c_theta) return false;                      // θθ
  if ((r_theta && c_qd) || (c_theta && r_qd)) return false;  // θq̇
  return true;
}

}  // namespace

int HermiteSimpsonLayout::HessianBlockNonzeros() const {
  int count = 0;
  for (int r = 0; r < nh(); ++r)
    for (int c = 0; c <= r; ++c) count += HessianEntry(n, r, c);
  return count;
}

void HermiteSimpsonDefects(const HermiteSimpsonLayout& layout, double h, const double* z,
                           const std::vector<PointDynamics>& points, double* c) {
  const int nx = layout.nx();
  XSTIFF_CHECK(static_cast<int>(points.size()) == layout.NumPoints());
  for (int k = 0; k < layout.N; ++k) {
    const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
    const double* xa = z + layout.Var(a, 0);
    const double* xm = z + layout.Var(m, 0);
    const double* xb = z + layout.Var(b, 0);
    const Eigen::VectorXd& fa = points[a].xdot;
    const Eigen::VectorXd& fm = points[m].xdot;
    const Eigen::VectorXd& fb = points[b].xdot;
    for (int i = 0; i < nx; ++i) {
      c[layout.Row(k, i)] = xb[i] - xa[i] - h / 6 * (fa[i] + 4 * fm[i] + fb[i]);
      c[layout.Row(k, nx + i)] = xm[i] - 0.5 * (xa[i] + xb[i]) - h / 8 * (fa[i] - fb[i]);
    }
  }
}

void HermiteSimpsonJacobian(const HermiteSimpsonLayout& layout, double h,
                            const std::vector<PointDynamics>* points, int* iRow, int* jCol,
                            double* values, const Eigen::MatrixXd* motor_jacobian) {
  const int n = layout.n, nx = layout.nx();
  XSTIFF_CHECK(!layout.motor || points == nullptr ||
               (motor_jacobian && motor_jacobian->rows() == n && motor_jacobian->cols() == 3 * n));
  int e = 0;
  auto emit = [&](int row, int col, double v) {
    if (iRow) {
      iRow[e] = row;
      jCol[e] = col;
    }
    if (values) values[e] = v;
    ++e;
  };
  for (int k = 0; k < layout.N; ++k) {
    const int point[3] = {2 * k, 2 * k + 1, 2 * k + 2};
    for (int block = 0; block < 2; ++block) {
      const DefectCoefficients co = block == 0 ? Simpson(h) : Hermite(h);
      for (int i = 0; i < nx; ++i) {
        const int row = layout.Row(k, block * nx + i);
        for (int p = 0; p < 3; ++p) {
          const int j = point[p];
          const double cx = co.cx[p], cf = co.cf[p];
          if (i < 2 * n) {
            // θ̇ = u, q̇ = q̇: f_i is one variable of the point, u_i (column 3n + i) or
            // q̇_(i−n) (column 2n + i − n); with motors column 3n + i is the state θ̇_i
            if (cx != 0) emit(row, layout.Var(j, i), cx);
            // (with a variable stiffness u sits after s: column nx + i)
            const int theta_rate = layout.motor ? 3 * n + i : layout.nx() + i;
            if (cf != 0) emit(row, layout.Var(j, i < n ? theta_rate : n + i), cf);
          } else if (i >= layout.sx()) {
            // stiffness row ṡ = w: the x-term s, the f-term w (column wx + i − sx)
            if (cx != 0) emit(row, layout.Var(j, i), cx);
            if (cf != 0) emit(row, layout.Var(j, layout.wx() + i - layout.sx()), cf);
          } else if (i >= 3 * n) {
            // motor row (Eq. 9): the x-term θ̇_i, then θ, q and τ of the point, constant
            if (cx != 0) emit(row, layout.Var(j, i), cx);
            if (cf != 0) {
              for (int c = 0; c < 3 * n; ++c) {
                const int col = c < 2 * n ? c : nx + c - 2 * n;  // [θ, q] then τ
                const double dfdx = points ? (*motor_jacobian)(i - 3 * n, c) : 0.0;
                emit(row, layout.Var(j, col), cf * dfdx);
              }
            }
          } else if (cf != 0) {
            // acceleration row: all of θ, q, q̇ (and s) of the point, x-term on the diagonal
            for (int col = 0; col < layout.nh(); ++col) {
              const double dfdx = points ? (*points)[j].A(i - 2 * n, col) : 0.0;
              emit(row, layout.Var(j, layout.HessianColumn(col)), cf * dfdx + (col == i ? cx : 0.0));
            }
          } else {
            emit(row, layout.Var(j, i), cx);
          }
        }
      }
    }
  }
  XSTIFF_CHECK(e == layout.JacobianNonzeros());
}

std::vector<Eigen::VectorXd> AccelerationWeights(const HermiteSimpsonLayout& layout, double h,
                                                 const double* lambda) {
  const int n = layout.n, nx = layout.nx();
  std::vector<Eigen::VectorXd> mu(layout.NumPoints(), Eigen::VectorXd::Zero(n));
  const DefectCoefficients s = Simpson(h), hm = Hermite(h);
  for (int k = 0; k < layout.N; ++k) {
    for (int p = 0; p < 3; ++p) {
      for (int i = 0; i < n; ++i) {
        const double lambda_simpson = lambda[layout.Row(k, 2 * n + i)];
        const double lambda_hermite = lambda[layout.Row(k, nx + 2 * n + i)];
        mu[2 * k + p][i] += s.cf[p] * lambda_simpson + hm.cf[p] * lambda_hermite;
      }
    }
  }
  return mu;
}

void HermiteSimpsonHessian(const HermiteSimpsonLayout& layout,
                           const std::vector<Eigen::MatrixXd>* blocks, int* iRow, int* jCol,
                           double* values) {
  const int n = layout.n;
  int e = 0;
  for (int j = 0; j < layout.NumPoints(); ++j) {
    for (int r = 0; r < layout.nh(); ++r) {  // [θ, q, q̇, s]: the motor and s rows are linear
      for (int c = 0; c <= r; ++c) {
        if (!HessianEntry(n, r, c)) continue;
        if (iRow) {
          iRow[e] = layout.Var(j, layout.HessianColumn(r));
          jCol[e] = layout.Var(j, layout.HessianColumn(c));
        }
        if (values) values[e] = blocks ? (*blocks)[j](r, c) : 0.0;
        ++e;
      }
    }
  }
  XSTIFF_CHECK(e == layout.HessianNonzeros());
}

}  // namespace xstiff
