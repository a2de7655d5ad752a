// An explicit stiffness matrix K, given row by row in the scenario.
#include "common/errors.h"
#include "stiffness/law_registry.h"

namespace xstiff {

LawEntry MatrixEntry() {
  return {"matrix", "an explicit symmetric K (rows of N·m/rad)", {"K"},
          [](const StiffnessSpec& spec, const LawContext& ctx) {
            const int n = ctx.n;
            if (static_cast<int>(spec.matrix.size()) != n) {
              throw InputError("K: expected " + std::to_string(n) + " rows, got " + std::to_string(spec.matrix.size()));
            }
            Eigen::MatrixXd K(n, n);
            for (int r = 0; r < n; ++r) {
              if (static_cast<int>(spec.matrix[r].size()) != n) {
                throw InputError("K: row " + std::to_string(r + 1) + " has " + std::to_string(spec.matrix[r].size()) +
                                 " entries, expected " + std::to_string(n));
              }
              for (int c = 0; c < n; ++c) K(r, c) = spec.matrix[r][c];
            }
            return std::make_unique<ConstantStiffness>(K, "explicit matrix K");
          }};
}

}  // namespace xstiff
