// Velocity peaks and bang-bang readings of a collocated throw.
#include "ocp/throw_analysis.h"

#include <algorithm>
#include <cmath>

namespace xstiff {

VelocityPeaks FindVelocityPeaks(const ElasticJointModel& model, ElasticJointData& data,
                                const Trajectory& traj) {
  const int n = model.n;
  const mjModel* m = model.m;
  VelocityPeaks peaks;
  peaks.joint_time.setZero(n);
  peaks.joint_value.setZero(n);
  peaks.link_time.setZero(n);
  peaks.link_value.setZero(n);
  for (int j = 0; j < traj.time.size(); ++j) {
    const Eigen::VectorXd x = traj.x.row(j).transpose();
    SetConfiguration(model, data, x.data() + n);
    mju_copy(data.d->qvel, x.data() + 2 * n, n);
    mj_comVel(m, data.d.get());
    for (int i = 0; i < n; ++i) {
      const double qd = std::abs(x[2 * n + i]);
      if (qd > peaks.joint_value[i]) {
        peaks.joint_value[i] = qd;
        peaks.joint_time[i] = traj.time[j];
      }
      // the body moved by the joint of dof i; [ω, v] in the world frame
      mjtNum vel[6];
      mj_objectVelocity(m, data.d.get(), mjOBJ_BODY, m->jnt_bodyid[m->dof_jntid[i]], vel, 0);
      const double w = Eigen::Map<const Eigen::Vector3d>(vel).norm();
      if (w > peaks.link_value[i]) {
        peaks.link_value[i] = w;
        peaks.link_time[i] = traj.time[j];
      }
    }
  }
  peaks.proximo_distal = true;
  for (int i = 1; i < n; ++i) {
    peaks.proximo_distal = peaks.proximo_distal && peaks.link_time[i] > peaks.link_time[i - 1];
  }
  return peaks;
}

Eigen::VectorXi SignChanges(const Eigen::MatrixXd& columns, double deadband) {
  Eigen::VectorXi changes = Eigen::VectorXi::Zero(columns.cols());
  for (int c = 0; c < columns.cols(); ++c) {
    int last = 0;  // sign of the last entry outside the deadband
    for (int r = 0; r < columns.rows(); ++r) {
      const double v = columns(r, c);
      if (std::abs(v) < deadband) continue;
      const int sign = v > 0 ? 1 : -1;
      if (last != 0 && sign != last) ++changes[c];
      last = sign;
    }
  }
  return changes;
}

Eigen::VectorXd FractionAtBound(const Trajectory& traj, double theta_dot_max, double tol) {
  const Eigen::ArrayXXd at = (traj.u.array().abs() >= theta_dot_max - tol).cast<double>();
  return at.colwise().mean().transpose();
}

}  // namespace xstiff
