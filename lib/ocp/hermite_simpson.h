// Hermite–Simpson collocation, separated form, of ẋ = f(x, u) (Eq. (12)) on [0, T].
//
// Grid: N intervals of length h = T/N; point j = 0..2N at time t_j = j·h/2, knots at even j,
// interval midpoints at odd j. Every point carries its own state and control.
//
// Decision vector (nw = 4n values per point, n joints):
//   z = [w_0, w_1, ..., w_2N],  w_j = [θ_j (n), q_j (n), q̇_j (n), u_j (n)]
//   z[Var(j, c)] with Var(j, c) = j·4n + c,  c ∈ [0, 4n);  size (2N + 1)·4n
//
// Constraints, interval k = 0..N−1 with a = 2k, m = 2k + 1, b = 2k + 2 (6n rows each):
//   row 6n·k + i,       i < 3n:  Simpson   x_b − x_a − h/6 (f_a + 4 f_m + f_b) = 0
//   row 6n·k + 3n + i,  i < 3n:  Hermite   x_m − (x_a + x_b)/2 − h/8 (f_a − f_b) = 0
// (Hargraves & Paris 1987; Kelly 2017, Eq. (6.3)-(6.4)). The initial state is fixed through
// the variable bounds, not through constraints.
//
// Jacobian: f = [u; q̇; a(θ, q, q̇)], so a θ- or q-row touches one column per f-term and one
// per x-term, an acceleration row touches all 3n state columns of a point. Nonzeros per
// interval: 15n² + 21n. Hessian of the Lagrangian: one lower-triangular (3n x 3n) block per
// point over [θ, q, q̇] without its θθ and θq̇ blocks (zero in Eq. (12)): 3n(3n+1)/2 − n(n+1)/2 − n²
// entries per point.
//
// Torque-controlled motors (motor = true, motor_dynamics.h): x = [θ, q, q̇, θ̇] (nx = 4n),
// u = τ, w_j = [θ_j, q_j, q̇_j, θ̇_j, τ_j] (nw = 5n), 8n rows per interval (the same Simpson rows
// for i < 4n, then the Hermite rows). The θ rows' f is θ̇, column 3n + i of the point, the
// column u has without motors, so the θ, q and acceleration rows are unchanged; a motor row
// θ̈ = B⁻¹(τ − K(θ − q)) touches θ, q and τ of a point through a constant (n x 3n) block:
// 15n² + 5n more nonzeros per interval. The motor rows are linear: the Hessian is as above.
//
// Variable stiffness (ns > 0, issue 30): ns stiffness states s last in x and their rates w = ṡ
// last in u: x = [θ, q, q̇, (θ̇,) s], u = [u, w], w_j = [x_j, u_j] (nw = nx + n + ns). An
// acceleration row touches s too (a = M⁻¹(−h − K(s)(q − θ))): 5n·ns more nonzeros per
// interval; an s row is linear like a θ row (ṡ = w): 10 nonzeros per interval each. The
// Hessian block of a point is over [θ, q, q̇, s] ((3n + ns) square): the ss and sq̇ blocks are
// zero (a is linear in s, and K(s)(q − θ) does not involve q̇), the sθ and sq blocks are not.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace xstiff {

struct HermiteSimpsonLayout {
  int n = 0;  // joints
  int N = 0;  // intervals
  bool motor = false;  // torque-controlled motors: θ̇ a state, u = τ
  int ns = 0;          // stiffness states (variable stiffness), 0: K constant

  int sx() const { return (motor ? 4 : 3) * n; }  // first s column of a point
  int nx() const { return sx() + ns; }
  int nu() const { return n + ns; }                // controls [u, w]
  int wx() const { return nx() + n; }              // first w column of a point
  int nw() const { return nx() + nu(); }
  int nh() const { return 3 * n + ns; }            // a point's Hessian block: [θ, q, q̇, s]
  int HessianColumn(int r) const { return r < 3 * n ? r : sx() + r - 3 * n; }
  int NumPoints() const { return 2 * N + 1; }
  int NumVariables() const { return NumPoints() * nw(); }
  int NumConstraints() const { return N * 2 * nx(); }
  int Var(int j, int c) const { return j * nw() + c; }
  int Row(int k, int i) const { return k * 2 * nx() + i; }  // i < nx Simpson, i ≥ nx Hermite
  int JacobianNonzeros() const {
    return N * (15 * n * n + 21 * n + (motor ? 15 * n * n + 5 * n : 0) + 5 * n * ns + 10 * ns);
  }
  int HessianBlockNonzeros() const;
  int HessianNonzeros() const { return NumPoints() * HessianBlockNonzeros(); }
};

// per-point evaluation of the dynamics: xdot = f(x_j, u_j) (nx), A = ∂a/∂[θ, q, q̇, s] (n x 3n + ns)
struct PointDynamics {
  Eigen::VectorXd xdot;
  Eigen::MatrixXd A;
};

// defects c (NumConstraints) from z and f at every point
void HermiteSimpsonDefects(const HermiteSimpsonLayout& layout, double h, const double* z,
                           const std::vector<PointDynamics>& points, double* c);

// one traversal fills the structure (points == nullptr: iRow, jCol) or the values
// (values != nullptr); it checks that it visits exactly JacobianNonzeros() entries.
// motor_jacobian: with layout.motor, ∂θ̈/∂[θ, q, τ] (n x 3n, constant; motor_dynamics.h)
void HermiteSimpsonJacobian(const HermiteSimpsonLayout& layout, double h,
                            const std::vector<PointDynamics>* points, int* iRow, int* jCol,
                            double* values, const Eigen::MatrixXd* motor_jacobian = nullptr);

// weights μ_j (n per point, acceleration rows only) with which f's acceleration components of
// point j enter λᵀc: the Lagrangian's curvature is Σ_j ∇²(μ_jᵀ a(x_j))
std::vector<Eigen::VectorXd> AccelerationWeights(const HermiteSimpsonLayout& layout, double h,
                                                 const double* lambda);

// one traversal over the Hessian's lower triangle: structure (blocks == nullptr) or values
// from one symmetric (nh x nh) block per point
void HermiteSimpsonHessian(const HermiteSimpsonLayout& layout,
                           const std::vector<Eigen::MatrixXd>* blocks, int* iRow, int* jCol,
                           double* values);

}  // namespace xstiff
