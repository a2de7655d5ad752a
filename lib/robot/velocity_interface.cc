#include "robot/velocity_interface.h"

#include <cmath>

#include "common/errors.h"
#include "model/model_numerics.h"

namespace xstiff {

JointVelocityInterface::JointVelocityInterface(mjModel* m, const RobotSpec& spec, const Eigen::VectorXd& q_initial) {
  if (m->nq != m->nv) throw InputError("robot: the velocity interface needs a model of hinge/slide joints only");
  const int nv = m->nv;
  dt_ = 1.0 / spec.control_rate;
  // libfranka: a cut-off of 1000 Hz (or more) disables the filter
  alpha_ = spec.filter_cutoff >= 1000 ? 1.0 : 1.0 - std::exp(-2 * M_PI * spec.filter_cutoff * dt_);

  K_ = PerJointValues(m, spec.stiffness, "franka_joint_impedance", "stiffness");
  tau_max_ = PerJointValues(m, spec.torque_limit, "franka_torque_limit", "torque_limit");
  JointLimits limits;
  limits.velocity = PerJointValues(m, spec.velocity_limit, "franka_velocity_limit", "velocity_limit");
  limits.acceleration = PerJointValues(m, spec.acceleration_limit, "franka_acceleration_limit", "acceleration_limit");
  limits.jerk = PerJointValues(m, spec.jerk_limit, "franka_jerk_limit", "jerk_limit");
  limits.q_min.setConstant(nv, -INFINITY);
  limits.q_max.setConstant(nv, INFINITY);
  std::vector<std::string> names;
  for (const ScalarJoint& j : ScalarJoints(m)) {
    names.push_back(j.name);
    if (m->jnt_limited[j.id]) {
      limits.q_min[j.dof_adr] = m->jnt_range[2 * j.id];
      limits.q_max[j.dof_adr] = m->jnt_range[2 * j.id + 1];
    }
  }
  limits_.emplace(limits, names, dt_);

  // critically damped per joint at the start: D_i = 2ζ√(K_i·(M_ii + armature))
  scratch_ = MakeData(m);
  mju_copy(scratch_->qpos, q_initial.data(), m->nq);
  mj_kinematics(m, scratch_.get());
  mj_comPos(m, scratch_.get());
  mj_crb(m, scratch_.get());
  D_.resize(nv);
  for (int i = 0; i < nv; ++i) {
    D_[i] = 2 * spec.damping_ratio * std::sqrt(K_[i] * scratch_->qM[m->dof_Madr[i]]);
    m->dof_damping[i] += D_[i];  // the −D·q̇ part, integrated implicitly by MuJoCo's Euler
  }
  q_d_ = q_initial;
  qd_c_.setZero(nv);
  gravity_.setZero(nv);
  jacp_.resize(3 * nv);
}

std::optional<LimitViolation> JointVelocityInterface::Command(const Eigen::VectorXd& qd_des, double time) {
  qd_c_ += alpha_ * (qd_des - qd_c_);
  q_d_ += dt_ * qd_c_;
  return limits_->Check(q_d_, qd_c_, time);
}

void JointVelocityInterface::Torque(const mjModel* m, const mjData* d, Eigen::VectorXd& tau) {
  // g(q) = −Σ_b J_com,bᵀ·m_b·g₀ from the kinematics mj_step1 left in d (no second pass)
  gravity_.setZero();
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_mass[b] == 0) continue;
    mj_jacBodyCom(m, d, jacp_.data(), nullptr, b);
    for (int i = 0; i < m->nv; ++i) {
      gravity_[i] -= m->body_mass[b] * (jacp_[i] * m->opt.gravity[0] + jacp_[m->nv + i] * m->opt.gravity[1] +
                                        jacp_[2 * m->nv + i] * m->opt.gravity[2]);
    }
  }

  bool saturated = false;
  for (int i = 0; i < m->nv; ++i) {
    const double applied = gravity_[i] + K_[i] * (q_d_[i] - d->qpos[i]) + D_[i] * qd_c_[i];
    // the motor torque is applied − D·q̇ (the damping part MuJoCo adds): keep it within ±τ_max
    const double damping_part = D_[i] * d->qvel[i];
    const double lo = -tau_max_[i] + damping_part, hi = tau_max_[i] + damping_part;
    tau[i] = std::min(hi, std::max(lo, applied));
    saturated = saturated || tau[i] != applied;
  }
  if (saturated) ++saturations_;
}

}  // namespace xstiff
