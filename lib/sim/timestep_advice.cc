#include "sim/timestep_advice.h"

#include "dynamics/motor_modes.h"

#include <cmath>
#include <sstream>

#include "dynamics/modes.h"

namespace xstiff {

double HighestModeFrequency(const BuiltStiffness& built) {
  if (built.K_ref.size() == 0 || built.K_ref.isZero(0)) return 0;
  try {
    const Modes modes = SolveModes(built.K_ref, built.M_ref);
    double highest = 0;
    for (int i = 0; i < modes.omega.size(); ++i) {
      if (std::isfinite(modes.omega[i])) highest = std::max(highest, modes.omega[i]);
    }
    return highest;
  } catch (const InputError&) {
    return 0;  // K or M unusable for an eigen-solve: the builder has already said why
  }
}

double HighestMotorModeFrequency(const BuiltStiffness& built, const MotorsSpec& motors) {
  const int n = static_cast<int>(built.K_ref.rows());
  if (n == 0 || motors.inertia.rows() != n) return 0;
  double highest = 0;
  try {
    const MotorModes modes = SolveMotorModes(0.5 * (built.K_ref + built.K_ref.transpose()), built.M_ref, motors.inertia);
    for (int i = 0; i < modes.omega.size(); ++i) {
      if (std::isfinite(modes.omega[i])) highest = std::max(highest, modes.omega[i]);
    }
  } catch (const InputError&) {
    // K or M unusable for an eigen-solve: the builder has already said why
  }
  if (motors.control == MotorControl::kVelocityLoop && static_cast<int>(motors.kp.size()) == n) {
    const Eigen::MatrixXd kp = Eigen::VectorXd::Map(motors.kp.data(), n).asDiagonal();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> loop(kp, motors.inertia);
    if (loop.info() == Eigen::Success) highest = std::max(highest, loop.eigenvalues().maxCoeff());
  }
  return highest;
}

double Rk4EnergyLoss(double omega, double h, double steps) {
  // R(iy) = (1 − y²/2 + y⁴/24) + i(y − y³/6), y = ωh; the energy scales with |R|² per step
  const double y = omega * h;
  const double re = 1 - y * y / 2 + std::pow(y, 4) / 24, im = y - std::pow(y, 3) / 6;
  return 1 - std::pow(re * re + im * im, steps);
}

std::string TimestepAdvice(double omega_max, double h, double duration, Integrator integrator) {
  if (!(omega_max > 0) || !(h > 0)) return "";
  const double wh = omega_max * h;
  const double steps = duration / h;
  std::ostringstream out;
  out.precision(3);
  out << "timestep " << h << " s: the stiffest mode (omega = " << omega_max << " rad/s at q_ref, Eq. 3) has omega*h = "
      << wh;
  if (integrator == Integrator::kRK4) {
    const double loss = Rk4EnergyLoss(omega_max, h, steps);
    if (loss <= 1e-4 && wh <= 1) return "";
    // the h at which the loss over the same duration is 1e-6 to leading order, steps·(ωh)⁶/72 =
    // 1e-6 with steps = T/h (the next term, (ωh)⁸/576, only lowers the loss)
    const double h_fine = std::pow(72e-6 / (duration * std::pow(omega_max, 6)), 1.0 / 5);
    out << "; RK4 removes about " << loss * 100 << " % of that mode's energy over the run (steps*(omega*h)^6/72)";
    if (wh > 2.8) out << " and is unstable beyond omega*h = 2.83";
    out << "; a timestep of " << h_fine << " s keeps it below 1e-6 (energy_drift bounds are meaningful then)";
    return out.str();
  }
  if (wh <= 1) return "";
  out << (integrator == Integrator::kEuler ? "; semi-implicit Euler is unstable beyond omega*h = 2"
                                           : "; the implicit integrator damps that mode strongly")
      << "; use a timestep below " << 1 / omega_max << " s";
  return out.str();
}

}  // namespace xstiff
