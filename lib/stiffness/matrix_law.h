// The parameters of law matrix: an explicit symmetric K, row by row (matrix_law.cc).
#pragma once

#include <vector>

#include "stiffness/law_params.h"

namespace xstiff {

struct MatrixParams {
  std::vector<std::vector<double>> K;  // (n x n) N·m/rad over the law's joints

  void VisitFields(ParamVisitor& v) { v.Matrix("K", K, {"N·m/rad", /*required=*/true}); }
};

}  // namespace xstiff
