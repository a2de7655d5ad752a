#include "ocp/vsa_spring.h"

#include <algorithm>

#include "common/errors.h"
#include "ocp/stiffness_power.h"

namespace xstiff {

VsaSpring::VsaSpring(const VsaOcp& vsa, const Trajectory& traj, const std::vector<ScalarJoint>& joints,
                     std::vector<int> act_adr)
    : vsa_(vsa), time_(traj.time), act_adr_(std::move(act_adr)), n_(static_cast<int>(joints.size())) {
  const int ns = vsa.ns();
  XSTIFF_CHECK(traj.x.cols() == 3 * n_ + ns && traj.u.cols() == n_ + ns && time_.size() % 2 == 1);
  s_ = traj.x.rightCols(ns);
  w_ = traj.u.rightCols(ns);
  for (const ScalarJoint& j : joints) {
    qpos_adr_.push_back(j.qpos_adr);
    dof_adr_.push_back(j.dof_adr);
  }
  s_now_.resize(ns);
  delta_.resize(n_);
  tau_.resize(n_);
  K_.resize(n_, n_);
}

void VsaSpring::SInto(double t, Eigen::VectorXd& s) const {
  // interval k and σ = τ/h ∈ [0, 1]; ∫_0^σh of the quadratic through w_a, w_m, w_b
  const int N = static_cast<int>(time_.size() - 1) / 2;
  const double T = time_[time_.size() - 1], h = T / N;
  t = std::clamp(t, 0.0, T);
  const int k = std::min(static_cast<int>(t / h), N - 1);
  const double sg = (t - k * h) / h, s2 = sg * sg, s3 = s2 * sg;
  const double ia = 2 * s3 / 3 - 1.5 * s2 + sg, im = -4 * s3 / 3 + 2 * s2, ib = 2 * s3 / 3 - 0.5 * s2;
  for (int j = 0; j < s.size(); ++j) {
    s[j] = s_(2 * k, j) + h * (ia * w_(2 * k, j) + im * w_(2 * k + 1, j) + ib * w_(2 * k + 2, j));
  }
}

void VsaSpring::Add(const mjModel*, mjData* d) {
  SInto(d->time, s_now_);
  K_.setZero();
  for (int j = 0; j < vsa_.ns(); ++j) K_ += s_now_[j] * vsa_.basis[j];
  for (int i = 0; i < n_; ++i) delta_[i] = d->qpos[qpos_adr_[i]] - d->act[act_adr_[i]];  // q − θ
  tau_.noalias() = -K_ * delta_;
  for (int i = 0; i < n_; ++i) d->qfrc_passive[dof_adr_[i]] += tau_[i];
}

Eigen::VectorXd VsaSpring::S(double t) const {
  Eigen::VectorXd s(vsa_.ns());
  SInto(t, s);
  return s;
}

Eigen::VectorXd VsaSpring::SDot(double t) const {
  const int N = static_cast<int>(time_.size() - 1) / 2;
  const double T = time_[time_.size() - 1], h = T / N;
  t = std::clamp(t, 0.0, T);
  const int k = std::min(static_cast<int>(t / h), N - 1);
  const double sg = (t - k * h) / h;
  const double la = 2 * (sg - 0.5) * (sg - 1), lm = -4 * sg * (sg - 1), lb = 2 * sg * (sg - 0.5);
  return (la * w_.row(2 * k) + lm * w_.row(2 * k + 1) + lb * w_.row(2 * k + 2)).transpose();
}

Eigen::VectorXd VsaSpring::Deflection(const mjData* d) const {
  Eigen::VectorXd delta(n_);
  for (int i = 0; i < n_; ++i) delta[i] = d->act[act_adr_[i]] - d->qpos[qpos_adr_[i]];
  return delta;
}

Eigen::MatrixXd VsaSpring::Stiffness(const mjData* d) const {
  const Eigen::VectorXd s = S(d->time);
  return vsa_.K(s.data());
}

double VsaSpring::Energy(const mjData* d) const {
  const Eigen::VectorXd delta = Deflection(d);
  return 0.5 * delta.dot(Stiffness(d) * delta);
}

double VsaSpring::Power(const mjData* d) const {
  const Eigen::VectorXd theta = Deflection(d), zero = Eigen::VectorXd::Zero(n_);
  return StiffnessPower(vsa_, theta, zero, SDot(d->time));
}

}  // namespace xstiff
