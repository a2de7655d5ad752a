#include "stiffness/spring_force.h"

#include "common/errors.h"

namespace xstiff {

SpringForce::SpringForce(const mjModel* m, std::vector<ScalarJoint> joints, std::unique_ptr<StiffnessLaw> law,
                         SpringAnchor anchor)
    : joints_(std::move(joints)), law_(std::move(law)), anchor_(std::move(anchor)) {
  const int n = static_cast<int>(joints_.size());
  XSTIFF_CHECK(law_ != nullptr);
  XSTIFF_CHECK(anchor_.act_adr.empty() ? anchor_.q_ref.size() == n : static_cast<int>(anchor_.act_adr.size()) == n);
  full_M_.assign(static_cast<size_t>(m->nv) * m->nv, 0.0);
  q_.setZero(n);
  delta_.setZero(n);
  tau_.setZero(n);
  M_.setZero(n, n);
  K_.setZero(n, n);
  constant_ = law_->IsConstant();
  needs_mass_matrix_ = law_->NeedsMassMatrix();
  // a constant K is evaluated once here, never in the callback
  if (constant_) law_->Evaluate({q_, M_}, K_);
}

void SpringForce::Deflection(const mjData* d, Eigen::VectorXd& delta) const {
  const int n = static_cast<int>(joints_.size());
  if (anchor_.act_adr.empty()) {
    for (int i = 0; i < n; ++i) delta[i] = d->qpos[joints_[i].qpos_adr] - anchor_.q_ref[i];
  } else {
    for (int i = 0; i < n; ++i) delta[i] = d->qpos[joints_[i].qpos_adr] - d->act[anchor_.act_adr[i]];
  }
}

void SpringForce::MassBlock(const mjModel* m, const mjData* d, std::vector<mjtNum>& full, Eigen::MatrixXd& M) const {
  // qM is valid in mjcb_passive: the position stage (mj_crb) runs before mj_passive
  mj_fullM(m, full.data(), d->qM);
  const int n = static_cast<int>(joints_.size());
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) M(r, c) = full[joints_[r].dof_adr * m->nv + joints_[c].dof_adr];
  }
}

void SpringForce::Add(const mjModel* m, mjData* d) {
  const int n = static_cast<int>(joints_.size());
  Deflection(d, delta_);
  if (!constant_) {
    for (int i = 0; i < n; ++i) q_[i] = d->qpos[joints_[i].qpos_adr];
    if (needs_mass_matrix_) MassBlock(m, d, full_M_, M_);
    law_->Evaluate({q_, M_}, K_);
  }
  // plain loops: for n ≤ 7 Eigen's dynamic-size GEMV dispatch costs more than the arithmetic
  const double* K = K_.data();  // column-major (n x n)
  for (int r = 0; r < n; ++r) {
    double tau = 0;
    for (int c = 0; c < n; ++c) tau += K[c * n + r] * delta_[c];
    d->qfrc_passive[joints_[r].dof_adr] -= tau;
    tau_[r] = -tau;
  }
}

Eigen::MatrixXd SpringForce::Stiffness(const mjModel* m, const mjData* d) const {
  if (law_->IsConstant()) return K_;
  const int n = static_cast<int>(joints_.size());
  std::vector<mjtNum> full(static_cast<size_t>(m->nv) * m->nv);
  Eigen::VectorXd q(n);
  Eigen::MatrixXd M(n, n), K(n, n);
  for (int i = 0; i < n; ++i) q[i] = d->qpos[joints_[i].qpos_adr];
  if (law_->NeedsMassMatrix()) MassBlock(m, d, full, M);
  law_->Evaluate({q, M}, K);
  return K;
}

Eigen::VectorXd SpringForce::Torque(const mjModel* m, const mjData* d) const {
  Eigen::VectorXd delta(joints_.size());
  Deflection(d, delta);
  return -Stiffness(m, d) * delta;
}

double SpringForce::Energy(const mjModel* m, const mjData* d) const {
  Eigen::VectorXd delta(joints_.size());
  Deflection(d, delta);
  return 0.5 * delta.dot(Stiffness(m, d) * delta);
}

}  // namespace xstiff
