// The motor-speed bound |θ̇| ≤ θ̇_max at every instant of a torque-controlled throw, not only at
// the collocation points (the way control_shape.h bounds u).
//
// With torque-controlled motors θ̇ is a state. On interval k Hermite–Simpson's state is the cubic
// with the values x_a, x_b and the slopes f_a, f_b at its ends (trajectory_rollout.h), once the
// defects hold. In Bernstein form, s = τ/h ∈ [0, 1], its control points are
//   x_a,  x_a + (h/3) f_a,  x_b − (h/3) f_b,  x_b,
// and the cubic lies in their convex hull. For θ̇ the slope is θ̈ = B⁻¹(τ − K(θ − q)) (Eq. 9),
// linear in the point's variables, so the two inner control points are linear rows:
//   c⁺ = θ̇_a + (h/3) θ̈_a,   c⁻ = θ̇_b − (h/3) θ̈_b,    |c| ≤ θ̇_max,
// which with the variable bounds on θ̇_a, θ̇_b bound the interpolated θ̇(t) everywhere (sufficient,
// a little conservative). Without them the Fig. 10 replays reached |θ̇| = 2.46 rad/s for θ̇_max = 2
// (B = 0.01 kg·m², tau_max = 10 N·m, N = 100) between the points. Linear: their Hessian is
// zero, their Jacobian constant; they come after the control-shape rows.
#pragma once

#include "ocp/hermite_simpson.h"
#include "ocp/motor_dynamics.h"

namespace xstiff {

// rows: 2·N·n with motors (0 without), row k·2n + i (c⁺ of joint i) and k·2n + n + i (c⁻)
inline int MotorRateShapeRows(const HermiteSimpsonLayout& L) { return L.motor ? 2 * L.N * L.n : 0; }
// each row: θ̇_i, then θ, q and τ of one point (3n)
inline int MotorRateShapeNonzeros(const HermiteSimpsonLayout& L) { return MotorRateShapeRows(L) * (1 + 3 * L.n); }

// c⁺, c⁻ into c (MotorRateShapeRows); h the interval (s)
void MotorRateShapeValues(const HermiteSimpsonLayout& L, double h, const MotorRow& row, const double* z, double* c);

// the constant Jacobian (row offset first_row): iRow/jCol, or values
void MotorRateShapeJacobian(const HermiteSimpsonLayout& L, double h, const MotorRow& row, int first_row, int* iRow,
                            int* jCol, double* values);

}  // namespace xstiff
