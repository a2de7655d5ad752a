// The control bound at every instant, not only at the collocation points (issue 14: the replay
// applied max |u| = 2.48 rad/s for θ̇_max = 2, the quadratic overshooting between the points).
//
// On interval k Hermite–Simpson's control is the quadratic through u_a, u_m, u_b
// (trajectory_rollout.h). In Bernstein form, with s = τ/h ∈ [0, 1],
//   u(s) = u_a (1−s)² + c·2s(1−s) + u_b s²,   c = 2 u_m − ½(u_a + u_b),
// a convex combination of u_a, c and u_b for every s. So |u_a|, |u_b| ≤ θ̇_max (the variable
// bounds) and |c| ≤ θ̇_max (one linear row per joint and interval, here) bound u(t) everywhere.
// It is sufficient, not necessary (u_a = u_b = 0, u_m = 0.6·θ̇_max stays within the bound with
// c = 1.2·θ̇_max), so the optimum may lose a little; docs/optimal_control.md gives how much.
// The rows are linear: their Hessian is zero, and they come after the defects. With
// torque-controlled motors the control is τ and the bound tau_max_i (ThrowTranscription::ControlBound).
// With a variable stiffness the controls are [u, w] (nu = n + ns) and w's rows bound |ṡ| ≤ w_max.
#pragma once

#include "ocp/hermite_simpson.h"

namespace xstiff {

// rows: N·nu, row k·nu + i for control i on interval k
inline int ControlShapeRows(const HermiteSimpsonLayout& L) { return L.N * L.nu(); }
inline int ControlShapeNonzeros(const HermiteSimpsonLayout& L) { return 3 * L.N * L.nu(); }

// c_ki = 2 u_m − ½(u_a + u_b) into c (ControlShapeRows)
void ControlShapeValues(const HermiteSimpsonLayout& L, const double* z, double* c);

// the constant Jacobian: (row offset `first_row`) iRow/jCol, or values (−½, 2, −½)
void ControlShapeJacobian(const HermiteSimpsonLayout& L, int first_row, int* iRow, int* jCol, double* values);

}  // namespace xstiff
