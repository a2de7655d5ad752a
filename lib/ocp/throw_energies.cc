// Cross-coupling and per-link energies of the throw (definitions in the header).
#include "ocp/throw_energies.h"

#include "common/errors.h"

namespace xstiff {

Eigen::VectorXd CrossCouplingEnergies(const Eigen::MatrixXd& K, const Eigen::VectorXd& theta,
                                      const Eigen::VectorXd& q) {
  const int n = static_cast<int>(K.rows());
  XSTIFF_CHECK(K.cols() == n && theta.size() == n && q.size() == n);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (j != i) e[i] += K(i, j) * (theta[j] - q[j]) * (theta[j] - q[j]);
    }
  }
  return e;
}

Eigen::VectorXd LinkKineticEnergies(const mjModel* m, const mjData* d) {
  Eigen::VectorXd e(m->nbody - 1);
  for (int b = 1; b < m->nbody; ++b) {
    // [ω, v] at the centre of mass in the inertial (principal) frame: flg_local = 1
    mjtNum vel[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, b, vel, 1);
    double rot = 0;
    for (int k = 0; k < 3; ++k) rot += m->body_inertia[3 * b + k] * vel[k] * vel[k];
    e[b - 1] = 0.5 * rot + 0.5 * m->body_mass[b] * mju_dot3(vel + 3, vel + 3);
  }
  return e;
}

}  // namespace xstiff
