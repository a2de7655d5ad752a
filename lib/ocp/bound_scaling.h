// Ipopt's user scaling for a throw with a variable stiffness (`optimal_control.scaling: bounds`):
// the stiffness states s_j in units of their upper bound s_max,j and their rates w_j in units of
// w_max, so every variable the solver steps in is of order one (the others are rad and rad/s
// already; s reaches 150 1/s² and w 1500 1/s³ in the shipped designs). Ipopt applies none of its
// own scaling once the user's is on, so the rows are scaled by its gradient-based rule: a row
// whose largest derivative in the scaled variables, at the starting point, exceeds 100
// (nlp_scaling_max_gradient) is multiplied by 100 over it. The objective is left as it is.
//
// Measured (docs/optimal_control.md, "Variable stiffness"): 2-8 times fewer iterations on the
// fast designs, and the multistart's best moves to another local optimum on some of them.
#pragma once

#include <vector>

#include "ocp/hermite_simpson.h"
#include "ocp/throw_problem.h"

namespace xstiff {

struct NlpScaling {
  std::vector<double> x;  // per variable: Ipopt solves in x · scale
  std::vector<double> g;  // per constraint row
};

// `rows`: the NLP's constraint count; the constraint Jacobian at the starting point as triplets
// (jac_rows, jac_cols, jac_values: C indices).
NlpScaling BoundScaling(const HermiteSimpsonLayout& layout, const VsaOcp& vsa, int rows, const std::vector<int>& jac_rows,
                        const std::vector<int>& jac_cols, const std::vector<double>& jac_values);

}  // namespace xstiff
