// `xstiff modes --motor-inertia B`: the 2n modes of the elastic joints with their motors
// (dynamics/motor_modes.h, Spong's model), printed after the link-side modes of Eq. (3).
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynamics/motor_modes.h"

namespace xstiff::cli {

// --motor-inertia as written, checked before the model is loaded:
//   "b"            every motor b (B = b·I)
//   "b1,b2,..."    one per joint of the law, in its order (B = diag)
//   "scaled:β"     B = β·M(q_ref) on the law's joints, β > 0 (with K = λ·M the closed form)
// kg·m² for a hinge, kg for a slide. Throws InputError starting with --motor-inertia.
struct MotorInertiaFlag {
  enum class Form { kUniform, kPerJoint, kScaled };
  std::string text;
  Form form = Form::kUniform;
  std::vector<double> values;  // b; b_1..b_n; β
};
MotorInertiaFlag ParseMotorInertia(const std::string& text);

// B (n x n) for the law's joints; M_ref (n x n) their inertia. InputError for a per-joint list
// of the wrong length.
Eigen::MatrixXd MotorInertiaMatrix(const MotorInertiaFlag& flag, const Eigen::MatrixXd& M_ref,
                                   const std::vector<std::string>& joints);

// What is printed, solved once.
struct MotorModesReport {
  MotorInertiaFlag flag;
  Eigen::MatrixXd B;                   // (n x n) kg·m² | kg
  MotorModes modes;                    // (2n)
  double spread = 0;                   // over the non-zero modes; NaN for an unstable one
  std::vector<std::string> coordinates;  // (2n) "q:joint1", ..., "theta:joint1", ...
  bool gravity = false;                // G on the link side (--gravity)
  double closed_form_omega = 0;        // rad/s √(λ(1 + 1/β)), 0 when the closed form does not apply
};

// K, M_ref (n x n) of the law's joints, G their gravity stiffness or empty; omega_nominal the
// law's √λ (stiffness_builder.h); scaled_inertia: the law is K = λ·M. Wraps a bad B's
// InputError as --motor-inertia's.
MotorModesReport SolveMotorModesReport(const MotorInertiaFlag& flag, const Eigen::MatrixXd& K,
                                       const Eigen::MatrixXd& M_ref, const Eigen::MatrixXd& G,
                                       const std::vector<std::string>& joints, bool scaled_inertia,
                                       double omega_nominal);

void PrintMotorModes(const MotorModesReport& report);
nlohmann::ordered_json MotorModesJson(const MotorModesReport& report);

}  // namespace xstiff::cli
