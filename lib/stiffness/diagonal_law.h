// The parameters of law diagonal, K = diag(k): series-elastic joints, no cross-coupling
// (diagonal_law.cc).
#pragma once

#include <vector>

#include "stiffness/law_params.h"

namespace xstiff {

struct DiagonalParams {
  std::vector<double> k;  // N·m/rad: one value for every joint, or one per joint

  void VisitFields(ParamVisitor& v) { v.JointValues("k", k, {"N·m/rad", /*required=*/true}); }
};

}  // namespace xstiff
