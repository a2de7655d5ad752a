// The end-effector site of an arm and central differences: shared by the tree-dynamics tests
// (tests/unit/dynamics/tree_dynamics_test.cc, tests/e2e/tree_dynamics_test.cc).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>

namespace xstiff::test {

// the site named ee, else the model's last site
inline int SiteOf(const mjModel* m) {
  const int ee = mj_name2id(m, mjOBJ_SITE, "ee");
  return ee >= 0 ? ee : m->nsite - 1;
}

// central differences of f at x along every coordinate (step chosen for doubles: the
// truncation error is O(step²) ~ 1e-10 and round-off O(ε/step) ~ 1e-11 of the scale)
template <typename F>
inline Eigen::MatrixXd CentralDifferences(F f, const Eigen::VectorXd& x, double step) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd D(f0.size(), x.size());
  for (int i = 0; i < x.size(); ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += step;
    xm[i] -= step;
    D.col(i) = (f(xp) - f(xm)) / (2 * step);
  }
  return D;
}

}  // namespace xstiff::test
