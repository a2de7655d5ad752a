// Cross-coupling stiffness shaped like the mass matrix: every eigenvalue of Eq. (3) equals λ_s.
//   mode fixed:          K = λ_s·M(q_ref)            (Eq. 10), constant
//   mode configuration:  K(q) = λ_s·M(q)             (Eq. 5), re-evaluated at every stage
//   gravity_aware:       K = λ_s·M(q_ref) − G(q_ref) so that K + G = λ_s·M(q_ref): gravity's own
//                        stiffness G = ∂g/∂q would otherwise split the single resonance.
#include "stiffness/scaled_inertia_law.h"

#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "stiffness/law_registry.h"

namespace xstiff {
namespace {

class ConfigurationScaledInertia : public StiffnessLaw {
 public:
  explicit ConfigurationScaledInertia(double lambda_s) : lambda_s_(lambda_s) {}
  bool IsConstant() const override { return false; }
  bool NeedsMassMatrix() const override { return true; }
  void Evaluate(const StiffnessInput& in, Eigen::MatrixXd& K) const override { K.noalias() = lambda_s_ * in.M; }
  std::string Describe() const override {
    std::ostringstream s;
    s << "scaled_inertia K(q) = " << lambda_s_ << "·M(q)  (Eq. 5)";
    return s.str();
  }

 private:
  double lambda_s_;  // 1/s²
};

std::unique_ptr<StiffnessLaw> Make(const ScaledInertiaParams& p, const LawContext& ctx) {
  if (!(p.lambda > 0)) throw InputError("lambda: expected a positive number (1/s²)");
  if (p.mode == StiffnessMode::kConfiguration) {
    if (p.gravity_aware) {
      throw InputError("gravity_aware: only for mode fixed (G would have to be re-evaluated at every step)");
    }
    return std::make_unique<ConfigurationScaledInertia>(p.lambda);
  }
  std::ostringstream s;
  s << "scaled_inertia K = " << p.lambda << "·M(q_ref)";
  Eigen::MatrixXd K = p.lambda * ctx.M_ref;
  if (p.gravity_aware) {
    K -= ctx.G_ref;
    s << " − G(q_ref)";
  }
  s << "  (Eq. 10)";
  return std::make_unique<ConstantStiffness>(K, s.str());
}

}  // namespace

LawEntry ScaledInertiaEntry() {
  return MakeLawEntry<ScaledInertiaParams>(
      "scaled_inertia", "K = λ·M(q_ref) (fixed, Eq. 10) or λ·M(q) (configuration, Eq. 5)", Make,
      // metrics.omega_nominal: every mode of Eq. (3) has ω = √λ
      [](const ScaledInertiaParams& p) { return p.lambda > 0 ? std::sqrt(p.lambda) : 0.0; });
}

}  // namespace xstiff
