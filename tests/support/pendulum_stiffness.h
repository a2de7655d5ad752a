// The stiffness spec of each law on the double pendulum, shared by
// tests/unit/stiffness/stiffness_test.cc and tests/e2e/stiffness_test.cc.
#pragma once

#include <string>

#include "stiffness/diagonal_law.h"
#include "stiffness/matrix_law.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_spec.h"
#include "stiffness/uncoupled_twin_law.h"

namespace xstiff::test {

// A spec of that law on the double pendulum: K = diag(50), 50·M, [[60, 5], [5, 20]] or the
// Frobenius twin of 50·M; a law not listed here gets its parameters' defaults.
inline StiffnessSpec Spec(const std::string& law, StiffnessMode mode = StiffnessMode::kFixed) {
  StiffnessSpec spec;
  spec.law = law;
  if (law == "diagonal") spec.params = DiagonalParams{{50}};
  if (law == "scaled_inertia") spec.params = ScaledInertiaParams{50, mode};
  if (law == "matrix") spec.params = MatrixParams{{{60, 5}, {5, 20}}};
  if (law == "uncoupled_twin") spec.params = UncoupledTwinParams{50, TwinMatch::kFrobenius, {}};
  return spec;
}

}  // namespace xstiff::test
