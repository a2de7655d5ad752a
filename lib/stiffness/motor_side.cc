#include "stiffness/motor_side.h"

#include "common/errors.h"

namespace xstiff {

MotorSide::MotorSide(MotorSideParams params, const Eigen::VectorXd& stage_link_torque)
    : params_(std::move(params)), link_torque_(stage_link_torque), n_(static_cast<int>(params_.B.rows())) {
  XSTIFF_CHECK(params_.control != MotorControl::kIdeal);
  XSTIFF_CHECK(link_torque_.size() == n_);
  XSTIFF_CHECK(params_.B.rows() == n_ && params_.B.cols() == n_);
  const MotorSlots& s = params_.slots;
  XSTIFF_CHECK(static_cast<int>(s.theta_act.size()) == n_ && static_cast<int>(s.rate_act.size()) == n_ &&
               static_cast<int>(s.theta_actuator.size()) == n_ && static_cast<int>(s.rate_actuator.size()) == n_);
  if (params_.control == MotorControl::kVelocityLoop) XSTIFF_CHECK(params_.kp.size() == n_);
  // B is symmetric positive definite (the loader checks it): its inverse once, by Cholesky
  B_inverse_ = params_.B.llt().solve(Eigen::MatrixXd::Identity(n_, n_));
  tau_.setZero(n_);
  theta_acc_.setZero(n_);
}

void MotorSide::TorqueInto(const mjData* d, Eigen::VectorXd& tau) const {
  const MotorSlots& s = params_.slots;
  for (int i = 0; i < n_; ++i) {
    const double command = d->ctrl[s.rate_actuator[i]];
    switch (params_.control) {
      case MotorControl::kFree: tau[i] = 0; break;
      case MotorControl::kTorque: tau[i] = command; break;
      case MotorControl::kVelocityLoop: tau[i] = params_.kp[i] * (command - d->act[s.rate_act[i]]); break;  // Eq. (11)
      case MotorControl::kIdeal: tau[i] = 0; break;  // not constructed
    }
  }
}

void MotorSide::Add(const mjModel*, mjData* d) {
  TorqueInto(d, tau_);
  // the spring's link torque this stage is −K(q − θ) = K(θ − q); on the motor it acts as −K(θ − q)
  const Eigen::VectorXd& link = link_torque_;
  const double* Binv = B_inverse_.data();  // column-major; plain loops for small n, as SpringForce
  for (int r = 0; r < n_; ++r) {
    double acc = 0;
    for (int c = 0; c < n_; ++c) acc += Binv[c * n_ + r] * (tau_[c] - link[c]);
    theta_acc_[r] = acc;  // Eq. (9): θ̈ = B⁻¹(τ − K(θ − q))
  }
  power_ = 0;
  for (int i = 0; i < n_; ++i) power_ += d->act[params_.slots.rate_act[i]] * tau_[i];
}

bool MotorSide::ActDot(const mjModel*, const mjData* d, int actuator, mjtNum* act_dot) const {
  const MotorSlots& s = params_.slots;
  if (actuator == s.work_actuator) {
    *act_dot = power_;
    return true;
  }
  for (int i = 0; i < n_; ++i) {
    if (actuator == s.theta_actuator[i]) {
      *act_dot = d->act[s.rate_act[i]];
      return true;
    }
    if (actuator == s.rate_actuator[i]) {
      *act_dot = theta_acc_[i];
      return true;
    }
  }
  return false;
}

Eigen::VectorXd MotorSide::Theta(const mjData* d) const {
  Eigen::VectorXd theta(n_);
  for (int i = 0; i < n_; ++i) theta[i] = d->act[params_.slots.theta_act[i]];
  return theta;
}

Eigen::VectorXd MotorSide::ThetaRate(const mjData* d) const {
  Eigen::VectorXd rate(n_);
  for (int i = 0; i < n_; ++i) rate[i] = d->act[params_.slots.rate_act[i]];
  return rate;
}

Eigen::VectorXd MotorSide::Torque(const mjData* d) const {
  Eigen::VectorXd tau(n_);
  TorqueInto(d, tau);
  return tau;
}

double MotorSide::KineticEnergy(const mjData* d) const {
  const Eigen::VectorXd rate = ThetaRate(d);
  return 0.5 * rate.dot(params_.B * rate);
}

double MotorSide::Power(const mjData* d) const { return ThetaRate(d).dot(Torque(d)); }

double MotorSide::Work(const mjData* d) const { return params_.slots.work_act >= 0 ? d->act[params_.slots.work_act] : 0; }

}  // namespace xstiff
