#include "modes_motor.h"

#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>

#include "common/errors.h"
#include "common/join.h"
#include "number_text.h"

namespace xstiff::cli {
namespace {

constexpr const char* kFlag = "--motor-inertia";
constexpr const char* kScaledPrefix = "scaled:";

// K = λ·M_ref made by the law from the same M_ref is equal to it to round-off; gravity_aware's
// K = λ·M − G differs from it by G, far above this
constexpr double kScaledLawTolerance = 1e-12;  // relative (Eigen's isApprox, Frobenius norm)

}  // namespace

MotorInertiaFlag ParseMotorInertia(const std::string& text) {
  MotorInertiaFlag flag;
  flag.text = text;
  const std::string forms = " (one b for every motor, b1,b2,... one per joint, or scaled:β for B = β·M; kg·m² for a hinge, kg for a slide)";
  if (text.empty()) throw InputError(std::string(kFlag) + ": expected a motor inertia" + forms);
  if (text.compare(0, std::strlen(kScaledPrefix), kScaledPrefix) == 0) {
    flag.form = MotorInertiaFlag::Form::kScaled;
    const std::string beta = text.substr(std::strlen(kScaledPrefix));
    flag.values = ParseList(beta, std::string(kFlag) + " scaled:β");
    if (flag.values.size() != 1 || !(flag.values[0] > 0)) {
      throw InputError(std::string(kFlag) + " scaled:β: expected one number β > 0 (B = β·M), got '" + beta + "'");
    }
    return flag;
  }
  flag.values = ParseList(text, kFlag);
  flag.form = flag.values.size() == 1 ? MotorInertiaFlag::Form::kUniform : MotorInertiaFlag::Form::kPerJoint;
  return flag;
}

Eigen::MatrixXd MotorInertiaMatrix(const MotorInertiaFlag& flag, const Eigen::MatrixXd& M_ref,
                                   const std::vector<std::string>& joints) {
  const int n = static_cast<int>(joints.size());
  XSTIFF_CHECK(M_ref.rows() == n && M_ref.cols() == n);
  switch (flag.form) {
    case MotorInertiaFlag::Form::kScaled:
      return flag.values[0] * M_ref;
    case MotorInertiaFlag::Form::kUniform:
      return flag.values[0] * Eigen::MatrixXd::Identity(n, n);
    case MotorInertiaFlag::Form::kPerJoint:
      break;
  }
  if (static_cast<int>(flag.values.size()) != n) {
    throw InputError(std::string(kFlag) + ": expected 1 value (every motor) or " + std::to_string(n) +
                     " (one per joint of the law: " + Join(joints, ", ") + "), got " +
                     std::to_string(flag.values.size()) + " in '" + flag.text + "'");
  }
  return Eigen::Map<const Eigen::VectorXd>(flag.values.data(), n).asDiagonal();
}

MotorModesReport SolveMotorModesReport(const MotorInertiaFlag& flag, const Eigen::MatrixXd& K,
                                       const Eigen::MatrixXd& M_ref, const Eigen::MatrixXd& G,
                                       const std::vector<std::string>& joints, bool scaled_inertia,
                                       double omega_nominal) {
  MotorModesReport r;
  r.flag = flag;
  r.B = MotorInertiaMatrix(flag, M_ref, joints);
  try {
    r.modes = SolveMotorModes(K, M_ref, r.B, G);
  } catch (const InputError& e) {
    throw InputError(std::string(kFlag) + " " + flag.text + ": " + e.what());
  }
  r.spread = NonZeroFrequencySpread(r.modes);
  r.gravity = G.size() > 0;
  for (const char* side : {"q:", "theta:"}) {
    for (const std::string& j : joints) r.coordinates.push_back(side + j);
  }
  // K = λ·M and B = β·M without gravity: every non-zero ω² = λ (1 + 1/β) (motor_modes.h)
  const double lambda = omega_nominal * omega_nominal;
  if (scaled_inertia && flag.form == MotorInertiaFlag::Form::kScaled && G.size() == 0 &&
      K.isApprox(lambda * M_ref, kScaledLawTolerance)) {
    r.closed_form_omega = std::sqrt(lambda * (1 + 1 / flag.values[0]));
  }
  return r;
}

void PrintMotorModes(const MotorModesReport& r) {
  const MotorModes& md = r.modes;
  const int n = static_cast<int>(r.B.rows());
  std::cout << "\nwith motor inertia B (" << kFlag << " " << r.flag.text;
  if (r.flag.form == MotorInertiaFlag::Form::kScaled) std::cout << ": B = " << r.flag.values[0] << "·M(q_ref)";
  std::cout << "), Spong's model [M 0; 0 B] ẍ + [K" << (r.gravity ? " + G" : "") << " −K; −K K] x = 0, x = [q; θ]";
  std::cout << "\n  B (kg·m² | kg):";
  for (int i = 0; i < n; ++i) {
    std::cout << (i ? "; " : " [");
    for (int c = 0; c < n; ++c) std::cout << (c ? ", " : "") << r.B(i, c);
  }
  std::cout << "]\n\n  mode     lambda (1/s²)     omega (rad/s)      f (Hz)    xi (mass-normalised: " << Join(r.coordinates, " ")
            << ")\n";
  for (int i = 0; i < md.lambda.size(); ++i) {
    std::cout << "  " << std::setw(4) << i + 1 << std::setw(18) << ColumnNumber(md.lambda[i], 6) << std::setw(18)
              << ColumnNumber(md.omega[i], 6) << std::setw(12) << ColumnNumber(md.omega[i] / (2 * M_PI), 4) << "    [";
    for (int c = 0; c < md.xi.rows(); ++c) std::cout << (c ? ", " : "") << ColumnNumber(md.xi(c, i), 6);
    std::cout << "]" << (md.zero[i] ? "  zero (rigid)" : "") << "\n";
  }
  const bool single = r.spread <= kSingleFrequencyTolerance;  // false for NaN
  std::cout << "\nzero (rigid) modes: " << md.zero_modes << " of " << md.lambda.size()
            << (md.zero_modes ? " (no spring stretched: q = θ, or a direction K does not stiffen)" : "")
            << "\nnon-zero modes single frequency: " << (single ? "yes" : "no")
            << ", freq_spread (ω_max − ω_min)/mean = " << ColumnNumber(r.spread, 6) << "\n";
  if (r.closed_form_omega > 0) {
    std::cout << "closed form (K = λ·M, B = β·M): every non-zero ω = √(λ(1 + 1/β)) = "
              << ColumnNumber(r.closed_form_omega, 6) << " rad/s\n";
  }
}

nlohmann::ordered_json MotorModesJson(const MotorModesReport& r) {
  const MotorModes& md = r.modes;
  nlohmann::ordered_json j;
  j["motor_inertia"] = r.flag.text;
  nlohmann::ordered_json B = nlohmann::ordered_json::array();
  for (int i = 0; i < r.B.rows(); ++i) {
    B.push_back(std::vector<double>(r.B.cols()));
    for (int c = 0; c < r.B.cols(); ++c) B[i][c] = r.B(i, c);
  }
  j["B"] = B;
  j["xi_coordinates"] = r.coordinates;
  j["zero_modes"] = md.zero_modes;
  j["freq_spread_nonzero"] = std::isfinite(r.spread) ? nlohmann::ordered_json(r.spread) : nlohmann::ordered_json(nullptr);
  j["single_frequency_nonzero"] = r.spread <= kSingleFrequencyTolerance;
  j["closed_form_omega_rad_s"] = r.closed_form_omega > 0 ? nlohmann::ordered_json(r.closed_form_omega) : nlohmann::ordered_json(nullptr);
  for (int i = 0; i < md.lambda.size(); ++i) {
    nlohmann::ordered_json mode;
    mode["lambda"] = md.lambda[i];
    // NaN (unstable) is not JSON: null, as freq_spread is
    mode["omega_rad_s"] = std::isfinite(md.omega[i]) ? nlohmann::ordered_json(md.omega[i]) : nlohmann::ordered_json(nullptr);
    mode["frequency_hz"] = std::isfinite(md.omega[i]) ? nlohmann::ordered_json(md.omega[i] / (2 * M_PI)) : nlohmann::ordered_json(nullptr);
    mode["zero"] = static_cast<bool>(md.zero[i]);
    mode["xi"] = std::vector<double>(md.xi.col(i).data(), md.xi.col(i).data() + md.xi.rows());
    j["modes"].push_back(mode);
  }
  return j;
}

}  // namespace xstiff::cli
