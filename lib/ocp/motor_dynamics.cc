// Eq. (9) as the OCP's motor row: values and the constant Jacobian.
#include "ocp/motor_dynamics.h"

#include "common/errors.h"

namespace xstiff {

MotorRow MakeMotorRow(const Eigen::MatrixXd& B, const Eigen::MatrixXd& K) {
  const Eigen::Index n = B.rows();
  XSTIFF_CHECK(B.cols() == n && K.rows() == n && K.cols() == n);
  MotorRow row;
  // B is symmetric positive definite (ValidateThrowProblem): its Cholesky factor inverts it
  row.B_inverse = B.llt().solve(Eigen::MatrixXd::Identity(n, n));
  row.BinvK = row.B_inverse * K;
  row.jacobian.resize(n, 3 * n);
  row.jacobian << -row.BinvK, row.BinvK, row.B_inverse;
  return row;
}

Eigen::VectorXd MotorAcceleration(const MotorRow& row, const double* theta, const double* q, const double* tau) {
  const Eigen::Index n = row.B_inverse.rows();
  const Eigen::Map<const Eigen::VectorXd> th(theta, n), qq(q, n), t(tau, n);
  return row.B_inverse * t - row.BinvK * (th - qq);
}

void FullDynamics(const ElasticJointModel& model, ElasticJointData& data, const MotorRow& row, const double* x,
                  const double* tau, double* xdot) {
  const int n = model.n;
  // the first 3n rows are Eq. (12)'s with θ̇ (x's last n entries) in the place of u
  Dynamics(model, data, x, x + 3 * n, xdot);
  Eigen::Map<Eigen::VectorXd>(xdot + 3 * n, n) = MotorAcceleration(row, x, x + n, tau);
}

}  // namespace xstiff
