#include "ocp/bound_scaling.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace xstiff {

namespace {
constexpr double kMaxGradient = 100;  // Ipopt's nlp_scaling_max_gradient default
}  // namespace

NlpScaling BoundScaling(const HermiteSimpsonLayout& layout, const VsaOcp& vsa, int rows, const std::vector<int>& jac_rows,
                        const std::vector<int>& jac_cols, const std::vector<double>& jac_values) {
  XSTIFF_CHECK(layout.ns == vsa.ns());
  XSTIFF_CHECK(jac_rows.size() == jac_cols.size() && jac_rows.size() == jac_values.size());
  NlpScaling out;
  out.x.assign(layout.NumVariables(), 1.0);
  // w_max = 0 (a fixed stiffness written as a VSA) leaves w in its own units: it is pinned at 0
  const double w_scale = vsa.w_max > 0 ? 1 / vsa.w_max : 1;
  for (int j = 0; j < layout.NumPoints(); ++j) {
    for (int k = 0; k < layout.ns; ++k) {
      out.x[layout.Var(j, layout.sx() + k)] = 1 / vsa.s_max[k];
      out.x[layout.Var(j, layout.wx() + k)] = w_scale;
    }
  }
  // ∂g/∂(x·scale) = ∂g/∂x / scale
  std::vector<double> largest(rows, 0.0);
  for (size_t e = 0; e < jac_values.size(); ++e) {
    const double d = std::fabs(jac_values[e] / out.x[jac_cols[e]]);
    largest[jac_rows[e]] = std::max(largest[jac_rows[e]], d);
  }
  out.g.resize(rows);
  for (int i = 0; i < rows; ++i) out.g[i] = largest[i] > kMaxGradient ? kMaxGradient / largest[i] : 1.0;
  return out;
}

}  // namespace xstiff
