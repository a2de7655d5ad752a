// The throw of Eq. (13)-(14) transcribed by Hermite–Simpson collocation (hermite_simpson.h):
// objective, defects, bounds and their derivatives as plain arrays over the decision vector z.
// Ipopt-free, so tests and other solvers can use it; throw_nlp.h forwards Ipopt's calls here.
//
//   objective  J(z) = −s(v),  v = J_site(q_2N) q̇_2N (Eq. (14)), s by ObjectiveKind
//   bounds     w_0 = [θ0, q0, 0] fixed (θ0 = q0 + K⁻¹ g(q0)),  |u_j| ≤ θ̇_max,
//              q_min ≤ q_j ≤ q_max,  |q̇_j| ≤ q̇_max (if given),  θ free
//   Hessian    σ ∇²J + Σ_j ∇²(μ_jᵀ a(x_j)), μ_j from the multipliers (AccelerationWeights)
// With torque-controlled motors (problem.motor, motor_dynamics.h): w_0 = [θ0, q0, 0, 0] fixed,
// |θ̇_j| ≤ θ̇_max (a state bound), |τ_j,i| ≤ tau_max_i; the motor rows add nothing to the Hessian.
// With a variable stiffness (problem.vsa): s_min ≤ s_j ≤ s_max, |w_j| ≤ w_max, s_0 = s0; a and
// its derivatives from a tape with s among its inputs (taped_acceleration.h), so exact
// derivatives are required (hinge and slide trees).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "ocp/elastic_dynamics.h"
#include "ocp/hermite_simpson.h"
#include "ocp/throw_problem.h"

namespace xstiff {

class ThrowTranscription {
 public:
  // model must outlive the transcription
  ThrowTranscription(const ThrowProblem& problem, const ElasticJointModel& model);

  const HermiteSimpsonLayout& layout() const { return layout_; }
  const ElasticJointModel& model() const { return model_; }
  double h() const { return h_; }                      // s, interval length T/N
  const Eigen::VectorXd& x_init() const { return x_init_; }
  double theta_dot_max() const { return problem_.theta_dot_max; }  // rad/s, |θ̇| bound
  // the bound on control i between the points (control_shape.h): θ̇_max, or tau_max_i (N·m) with motors
  // Eq. (9)'s row with torque-controlled motors, else nullptr
  const MotorRow* motor_row() const { return problem_.motor ? &motor_row_ : nullptr; }
  // control i ≥ n is the stiffness rate w (vsa): w_max
  double ControlBound(int i) const {
    if (i >= layout_.n) return problem_.vsa->w_max;
    return problem_.motor ? problem_.motor->tau_max[i] : problem_.theta_dot_max;
  }
  const VsaOcp* vsa() const { return problem_.vsa ? &*problem_.vsa : nullptr; }

  void Bounds(double* z_l, double* z_u) const;

  double Objective(const double* z);
  void ObjectiveGradient(const double* z, double* grad);
  void Constraints(const double* z, double* c);
  void JacobianStructure(int* iRow, int* jCol) const;
  void JacobianValues(const double* z, double* values);
  void HessianStructure(int* iRow, int* jCol) const;
  void HessianValues(const double* z, double sigma, const double* lambda, double* values);

  // ‖v‖ (m/s) at the final state of z, whatever the objective kind
  double EeSpeed(const double* z);
  // max |c| over all defects
  double MaxDefect(const double* z);

  // z <-> trajectory on the grid
  Eigen::VectorXd Pack(const Trajectory& traj) const;
  Trajectory Unpack(const double* z) const;

 private:
  double ObjectiveAt(const Eigen::VectorXd& qqd);  // J at [q, q̇] of the final point
  void AddObjectiveHessian(const double* z, double sigma, Eigen::MatrixXd& H);  // H += σ ∇²J
  // ∇J over [q, q̇] of the final point, exact (J = −s(v), v from exact_derivatives.h); false
  // where the model has no exact derivatives or s is not differentiable (‖v‖ = 0)
  bool ExactObjectiveGradient(const Eigen::VectorXd& qqd, Eigen::VectorXd& grad);
  void EvaluatePoints(const double* z, bool with_jacobian);

  ThrowProblem problem_;
  const ElasticJointModel& model_;
  ElasticJointData data_;
  HermiteSimpsonLayout layout_;
  double h_ = 0;
  Eigen::VectorXd x_init_;            // (nx) [θ0, q0, 0], with motors [θ0, q0, 0, 0]
  MotorRow motor_row_;                // Eq. (9) with motors (motor_dynamics.h), else empty
  Eigen::VectorXd q_min_, q_max_;     // rad (n)
  Eigen::VectorXd qd_max_;            // rad/s (n), kInf where unbounded
  std::shared_ptr<const TapedAcceleration> vsa_tape_;  // a(θ, q, q̇, s) with a variable stiffness
  std::vector<PointDynamics> points_;
  std::vector<Eigen::MatrixXd> hess_blocks_;
  Eigen::VectorXd a_;  // work: one point's acceleration
  Eigen::MatrixXd site_jacobian_;  // work: ∂v/∂[q, q̇] at the final point
};

}  // namespace xstiff
