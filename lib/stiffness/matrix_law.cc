// An explicit stiffness matrix K, given row by row in the scenario.
#include "stiffness/matrix_law.h"

#include "common/errors.h"
#include "stiffness/law_registry.h"

namespace xstiff {

LawEntry MatrixEntry() {
  return MakeLawEntry<MatrixParams>(
      "matrix", "an explicit symmetric K (rows of N·m/rad)", [](const MatrixParams& p, const LawContext& ctx) {
        const int n = ctx.n;
        if (static_cast<int>(p.K.size()) != n) {
          throw InputError("K: expected " + std::to_string(n) + " rows, got " + std::to_string(p.K.size()));
        }
        Eigen::MatrixXd K(n, n);
        for (int r = 0; r < n; ++r) {
          if (static_cast<int>(p.K[r].size()) != n) {
            throw InputError("K: row " + std::to_string(r + 1) + " has " + std::to_string(p.K[r].size()) +
                             " entries, expected " + std::to_string(n));
          }
          for (int c = 0; c < n; ++c) K(r, c) = p.K[r][c];
        }
        return std::unique_ptr<StiffnessLaw>(std::make_unique<ConstantStiffness>(K, "explicit matrix K"));
      });
}

}  // namespace xstiff
