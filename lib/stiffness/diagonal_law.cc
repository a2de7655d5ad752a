// Series-elastic stiffness: K = diag(k), one spring per joint, no coupling; and no spring.
#include <cmath>

#include "common/errors.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/law_registry.h"

namespace xstiff {

LawEntry NoStiffnessEntry() {
  return MakeLawEntry<NoParams>("none", "no spring: K = 0", [](const NoParams&, const LawContext& ctx) {
    return std::unique_ptr<StiffnessLaw>(
        std::make_unique<ConstantStiffness>(Eigen::MatrixXd::Zero(ctx.n, ctx.n), "none (K = 0)"));
  });
}

LawEntry DiagonalEntry() {
  return MakeLawEntry<DiagonalParams>(
      "diagonal", "K = diag(k): series-elastic joints, no cross-coupling",
      [](const DiagonalParams& p, const LawContext& ctx) {
        Eigen::VectorXd k(ctx.n);
        if (p.k.size() == 1) {
          k.setConstant(p.k[0]);
        } else if (static_cast<int>(p.k.size()) == ctx.n) {
          k = Eigen::Map<const Eigen::VectorXd>(p.k.data(), ctx.n);
        } else {
          throw InputError("k: expected one value or one per joint (" + std::to_string(ctx.n) + "), got " +
                           std::to_string(p.k.size()));
        }
        std::string text = "diagonal K = diag(";
        for (int i = 0; i < ctx.n; ++i) text += (i ? ", " : "") + std::to_string(k[i]);
        return std::unique_ptr<StiffnessLaw>(
            std::make_unique<ConstantStiffness>(k.asDiagonal().toDenseMatrix(), text + ")"));
      },
      // metrics.omega_nominal: √k for one k on every joint
      [](const DiagonalParams& p) { return p.k.size() == 1 && p.k[0] > 0 ? std::sqrt(p.k[0]) : 0.0; });
}

}  // namespace xstiff
