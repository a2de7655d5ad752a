// Uncoupled twins of the coupled K_c = λ·M(q_ref): diag(K_c), or k·I matched in stored energy,
// Frobenius norm or lowest modal frequency (uncoupled_twin_law.h gives the equations).
#include "stiffness/uncoupled_twin_law.h"

#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "stiffness/law_registry.h"

namespace xstiff {

Eigen::MatrixXd DiagonalTwin(const Eigen::MatrixXd& K_c) { return K_c.diagonal().asDiagonal().toDenseMatrix(); }

double EnergyTwinStiffness(const Eigen::MatrixXd& K_c, const Eigen::VectorXd& d) {
  XSTIFF_CHECK(d.squaredNorm() > 0);
  return d.dot(K_c * d) / d.squaredNorm();
}

double FrobeniusTwinStiffness(const Eigen::MatrixXd& K_c) {
  return K_c.norm() / std::sqrt(static_cast<double>(K_c.rows()));
}

double LowestFrequencyTwinStiffness(const Eigen::MatrixXd& K_c, const Eigen::MatrixXd& M) {
  // K_c v = ω² M v; eigenvalues come sorted ascending
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(K_c, M, Eigen::EigenvaluesOnly);
  XSTIFF_CHECK(modes.info() == Eigen::Success);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> mass(M, Eigen::EigenvaluesOnly);
  XSTIFF_CHECK(mass.info() == Eigen::Success);
  return modes.eigenvalues()(0) * mass.eigenvalues()(M.rows() - 1);
}

namespace {

// The energy twin's deflection direction: the given one, else q(0) − q_ref, else q̇(0) (the
// run starts at q_ref with a velocity: the direction the deflection grows in at first).
Eigen::VectorXd EnergyDirection(const UncoupledTwinParams& p, const LawContext& ctx) {
  if (!p.direction.empty()) {
    if (static_cast<int>(p.direction.size()) != ctx.n) {
      throw InputError("direction: expected one value per joint (" + std::to_string(ctx.n) + "), got " +
                       std::to_string(p.direction.size()));
    }
    const Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(p.direction.data(), ctx.n);
    if (!(d.squaredNorm() > 0)) throw InputError("direction: expected a non-zero vector");
    return d;
  }
  if (ctx.d_initial.squaredNorm() > 0) return ctx.d_initial;
  if (ctx.qd_initial.squaredNorm() > 0) return ctx.qd_initial;
  throw InputError("direction: match energy needs a deflection direction, and the run starts at q_ref at rest; "
                   "give direction: [one value per joint]");
}

std::unique_ptr<StiffnessLaw> Make(const UncoupledTwinParams& p, const LawContext& ctx) {
  if (!(p.lambda > 0)) throw InputError("lambda: expected a positive number (1/s²)");
  if (!p.direction.empty() && p.match != TwinMatch::kEnergy) {
    throw InputError("direction: only for match energy");
  }
  const Eigen::MatrixXd K_c = p.lambda * ctx.M_ref;
  std::ostringstream s;
  s << "uncoupled_twin of K_c = " << p.lambda << "·M(q_ref), match " << NameOf(kTwinMatchNames, p.match) << ": K = ";
  if (p.match == TwinMatch::kDiagonal) {
    const Eigen::MatrixXd K = DiagonalTwin(K_c);
    s << "diag(";
    for (int i = 0; i < ctx.n; ++i) s << (i ? ", " : "") << K(i, i);
    s << ")";
    return std::make_unique<ConstantStiffness>(K, s.str());
  }
  double k = 0;
  if (p.match == TwinMatch::kEnergy) k = EnergyTwinStiffness(K_c, EnergyDirection(p, ctx));
  if (p.match == TwinMatch::kFrobenius) k = FrobeniusTwinStiffness(K_c);
  if (p.match == TwinMatch::kLowestFrequency) k = LowestFrequencyTwinStiffness(K_c, ctx.M_ref);
  s << k << "·I";
  return std::make_unique<ConstantStiffness>(k * Eigen::MatrixXd::Identity(ctx.n, ctx.n), s.str());
}

}  // namespace

LawEntry UncoupledTwinEntry() {
  return MakeLawEntry<UncoupledTwinParams>(
      "uncoupled_twin",
      "an uncoupled K matched to K_c = λ·M(q_ref): diag(K_c), or k·I of equal energy, Frobenius norm or "
      "lowest frequency",
      Make,
      // metrics.omega_nominal: √λ, the coupled law's frequency (the lowest_frequency twin's lowest mode)
      [](const UncoupledTwinParams& p) { return p.lambda > 0 ? std::sqrt(p.lambda) : 0.0; });
}

}  // namespace xstiff
