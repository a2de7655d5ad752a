// The power of a variable stiffness's mechanism and the energy balance it closes (issue 30).
//
// With K(s) = Σ_j s_j K_j and ṡ = w, Eq. (8) M q̈ + h + K(s)(q − θ) = 0 gives, δ = θ − q,
//   d/dt [½ q̇ᵀM q̇ + V_g(q) + ½ δᵀK(s)δ] = θ̇ᵀK(s)δ + ½ δᵀK̇δ,   K̇ = Σ_j w_j K_j
// the motors' power P_motor = θ̇ᵀK(s)(θ − q) plus p_stiffness = ½ (θ − q)ᵀ K̇ (θ − q), the work
// rate of the mechanism that changes the stiffness (positive while it stiffens a deflected spring).
// Integrated over the throw: E(T) − E(0) = W_motor + W_stiffness, to the transcription's accuracy.
#pragma once

#include <map>
#include <string>

#include <Eigen/Dense>

#include "ocp/throw_problem.h"

namespace xstiff {

// p_stiffness (W) = ½ δᵀ (Σ_j w_j K_j) δ, δ = θ − q (n), w (ns)
double StiffnessPower(const VsaOcp& vsa, const Eigen::VectorXd& theta, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& w);

// P_motor (W) = θ̇ᵀ K (θ − q)
double MotorSpringPower(const Eigen::MatrixXd& K, const Eigen::VectorXd& theta, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& theta_dot);

// the powers at every point of a collocated variable-stiffness trajectory (2N + 1 each), and
// their integrals by Simpson's rule over each interval, the quadrature of Hermite–Simpson's defects
struct StiffnessWork {
  Eigen::VectorXd p_stiffness;  // W (2N+1)
  Eigen::VectorXd p_motor;      // W (2N+1)
  double W_stiffness = 0;       // J, ∫ p_stiffness dt
  double W_motor = 0;           // J, ∫ P_motor dt
};
StiffnessWork StiffnessWorkOf(const VsaOcp& vsa, const Trajectory& traj);

// metrics.json of a variable-stiffness throw (metrics/metric_names.h VsaThrowMetricNames), on
// the collocated trajectory: vsa_stiffness_work, vsa_motor_work (J), vsa_s_min, vsa_s_max,
// vsa_s_final (over every s_j and grid point; λ in 1/s² or k in N·m/rad), vsa_switches (sign
// changes of w = ṡ outside |w| < w_max/2, summed over the s_j)
std::map<std::string, double> VsaThrowMetrics(const VsaOcp& vsa, const Trajectory& traj);

}  // namespace xstiff
