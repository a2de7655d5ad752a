#include "dynamics/rigid_body.h"

#include "common/errors.h"

namespace xstiff {

void SetState(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  XSTIFF_CHECK(q.size() == m->nq && qd.size() == m->nv);
  mju_copy(d->qpos, q.data(), m->nq);
  mju_copy(d->qvel, qd.data(), m->nv);
}

Eigen::MatrixXd MassMatrix(const mjModel* m, mjData* d, const Eigen::VectorXd& q) {
  SetState(m, d, q, Eigen::VectorXd::Zero(m->nv));
  // position stage only: kinematics, com, composite rigid body inertia
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
  mj_fullM(m, M.data(), d->qM);
  return M;
}

Eigen::VectorXd BiasTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  SetState(m, d, q, qd);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  Eigen::VectorXd h(m->nv);
  mj_rne(m, d, 0, h.data());
  return h;
}

Eigen::VectorXd GravityTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& q) {
  return BiasTorque(m, d, q, Eigen::VectorXd::Zero(m->nv));
}

Eigen::MatrixXd GravityStiffness(const mjModel* m, mjData* d, const Eigen::VectorXd& q) {
  const double step = 1e-6;
  const int nv = m->nv;
  Eigen::MatrixXd G(nv, nv);
  for (int j = 0; j < nv; ++j) {
    Eigen::VectorXd plus = q, minus = q;
    plus[j] += step;
    minus[j] -= step;
    G.col(j) = (GravityTorque(m, d, plus) - GravityTorque(m, d, minus)) / (2 * step);
  }
  return 0.5 * (G + G.transpose());
}

}  // namespace xstiff
