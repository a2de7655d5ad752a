// The stiffness bound s_min ≤ s(t) ≤ s_max at every instant of a variable-stiffness throw, not
// only at the collocation points (the way motor_rate_shape.h bounds θ̇ of the motors).
//
// ṡ = w, w quadratic on each interval (control_shape.h), so s is the cubic Hermite–Simpson
// interpolates with values s_a, s_b and slopes w_a, w_b at the interval's ends
// (trajectory_rollout.h). In Bernstein form its control points are
//   s_a,  c⁺ = s_a + (h/3) w_a,  c⁻ = s_b − (h/3) w_b,  s_b,
// and the cubic lies in their convex hull: the variable bounds on s_a, s_b and
//   s_min ≤ c⁺, c⁻ ≤ s_max
// bound s(t) everywhere (sufficient, a little conservative). K(s) = Σ s_j K_j stays positive
// definite between the points as long as s_min > 0. Linear rows: zero Hessian, constant
// Jacobian; they come after the motor-speed rows (none with a variable stiffness).
#pragma once

#include "ocp/hermite_simpson.h"

namespace xstiff {

// rows: 2·N·ns, row k·2ns + j (c⁺ of s_j) and k·2ns + ns + j (c⁻)
inline int StiffnessShapeRows(const HermiteSimpsonLayout& L) { return 2 * L.N * L.ns; }
inline int StiffnessShapeNonzeros(const HermiteSimpsonLayout& L) { return 2 * StiffnessShapeRows(L); }

// c⁺, c⁻ into c (StiffnessShapeRows); h the interval (s)
void StiffnessShapeValues(const HermiteSimpsonLayout& L, double h, const double* z, double* c);

// the constant Jacobian (row offset first_row): iRow/jCol, or values (1, ±h/3)
void StiffnessShapeJacobian(const HermiteSimpsonLayout& L, double h, int first_row, int* iRow, int* jCol,
                            double* values);

}  // namespace xstiff
