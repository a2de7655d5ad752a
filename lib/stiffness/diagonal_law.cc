// Series-elastic stiffness: K = diag(k), one spring per joint, no coupling.
#include "common/errors.h"
#include "stiffness/law_registry.h"

namespace xstiff {

LawEntry NoStiffnessEntry() {
  return {"none", "no spring: K = 0", {},
          [](const StiffnessSpec&, const LawContext& ctx) {
            return std::make_unique<ConstantStiffness>(Eigen::MatrixXd::Zero(ctx.n, ctx.n), "none (K = 0)");
          }};
}

LawEntry DiagonalEntry() {
  return {"diagonal", "K = diag(k): series-elastic joints, no cross-coupling", {"k"},
          [](const StiffnessSpec& spec, const LawContext& ctx) {
            Eigen::VectorXd k(ctx.n);
            if (spec.k.size() == 1) {
              k.setConstant(spec.k[0]);
            } else if (static_cast<int>(spec.k.size()) == ctx.n) {
              k = Eigen::Map<const Eigen::VectorXd>(spec.k.data(), ctx.n);
            } else {
              throw InputError("k: expected one value or one per joint (" + std::to_string(ctx.n) +
                               "), got " + std::to_string(spec.k.size()));
            }
            std::string text = "diagonal K = diag(";
            for (int i = 0; i < ctx.n; ++i) text += (i ? ", " : "") + std::to_string(k[i]);
            return std::make_unique<ConstantStiffness>(k.asDiagonal().toDenseMatrix(), text + ")");
          }};
}

}  // namespace xstiff
