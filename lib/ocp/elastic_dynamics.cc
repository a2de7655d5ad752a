// Eq. (12) on MuJoCo: the position stage gives M(q), the velocity stage gives h(q, q̇).
#include "ocp/elastic_dynamics.h"

#include "common/errors.h"
#include "dynamics/rigid_body.h"
#include "dynamics/tree_dynamics.h"

namespace xstiff {
namespace {

// the tree's M(q) and h(q, q̇) against MuJoCo's at the reference pose and two fixed others:
// a model feature the tree does not know (one MuJoCo adds later, say) shows up here as a
// mismatch, and the derivatives fall back to finite differences instead of being wrong
std::string TreeMismatch(const mjModel* m, const KinematicTree& tree) {
  DataPtr d = MakeData(m);
  const int n = m->nv;
  for (double shift : {0.0, 0.37, -0.81}) {
    Eigen::VectorXd q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = m->qpos0[i] + shift * (1 + 0.3 * i);
      qd[i] = shift * (0.5 - 0.2 * i);
    }
    const TreePose<double> pose = PoseTree<double>(tree, q.data());
    const Eigen::MatrixXd M = MassMatrix(m, d.get(), q);
    const Eigen::VectorXd h = BiasTorque(m, d.get(), q, qd);
    // round-off of the two summation orders is ~1e-15 of the scale; 1e-9 leaves room, and
    // a missing term (a body, an armature, gravity) is far larger
    if ((TreeMassMatrix<double>(tree, pose) - M).norm() > 1e-9 * (1 + M.norm()) ||
        (TreeBias<double>(tree, pose, qd.data()) - h).norm() > 1e-9 * (1 + h.norm())) {
      return "the kinematic tree's M(q) or h(q, q̇) differs from MuJoCo's";
    }
  }
  return "";
}

}  // namespace

ElasticJointModel MakeElasticJointModel(const mjModel* m, const Eigen::MatrixXd& K,
                                        const std::string& site) {
  if (!m) throw InputError("elastic-joint model: mjModel is null; load the MJCF first");
  if (m->nq != m->nv) {
    throw InputError("elastic-joint model: nq != nv; use hinge or slide joints only "
                                "(ball and free joints have no elastic-joint form here)");
  }
  ElasticJointModel model;
  model.m = m;
  model.n = m->nv;
  if (K.rows() != model.n || K.cols() != model.n) {
    throw InputError("elastic-joint model: K is " + std::to_string(K.rows()) + "x" +
                                std::to_string(K.cols()) + " but the model has nv = " +
                                std::to_string(model.n) + "; give an nv x nv stiffness");
  }
  model.K = K;
  model.site = mj_name2id(m, mjOBJ_SITE, site.c_str());
  if (model.site < 0) {
    throw InputError("elastic-joint model: no site named '" + site +
                                "' in the MJCF; add <site name=\"" + site + "\"/> at the tip");
  }
  model.tree = ReadKinematicTree(m, model.site, &model.derivatives_note);
  if (model.derivatives_note.empty()) model.derivatives_note = TreeMismatch(m, model.tree);
  model.exact_derivatives = model.derivatives_note.empty();
  if (model.exact_derivatives) {
    model.taped_acceleration = std::make_shared<const TapedAcceleration>(model.tree, model.K);
    model.taped_site = std::make_shared<const TapedSiteVelocity>(model.tree);
  }
  return model;
}

ElasticJointData MakeElasticJointData(const ElasticJointModel& model) {
  ElasticJointData data;
  data.d = MakeData(model.m);
  const int n = model.n;
  data.h.setZero(n);
  data.r.setZero(n);
  data.a.setZero(n);
  data.MinvK.setZero(n, n);
  data.jacp.setZero(3, n);
  return data;
}

void SetConfiguration(const ElasticJointModel& model, ElasticJointData& data, const double* q) {
  const mjModel* m = model.m;
  mjData* d = data.d.get();
  mju_copy(d->qpos, q, model.n);
  // position stage: kinematics, com-based quantities, composite rigid body M, its factor
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
  // K's columns are contiguous (column-major), as mj_solveM expects its n right-hand sides
  mj_solveM(m, d, data.MinvK.data(), model.K.data(), model.n);
}

void AccelerationAtConfiguration(const ElasticJointModel& model, ElasticJointData& data,
                                 const double* theta, const double* qd) {
  const mjModel* m = model.m;
  mjData* d = data.d.get();
  const int n = model.n;
  // velocity stage: h = C(q, q̇) q̇ + g(q) from recursive Newton-Euler without acceleration
  mju_copy(d->qvel, qd, n);
  mj_comVel(m, d);
  mj_rne(m, d, 0, data.h.data());
  // r = −h − K(q − θ); a = M⁻¹ r
  Eigen::Map<const Eigen::VectorXd> q_vec(d->qpos, n), theta_vec(theta, n);
  data.r.noalias() = -data.h - model.K * (q_vec - theta_vec);
  mj_solveM(m, d, data.a.data(), data.r.data(), 1);
}

void Dynamics(const ElasticJointModel& model, ElasticJointData& data, const double* x,
              const double* u, double* xdot) {
  const int n = model.n;
  SetConfiguration(model, data, x + n);
  AccelerationAtConfiguration(model, data, x, x + 2 * n);
  mju_copy(xdot, u, n);               // θ̇ = u
  mju_copy(xdot + n, x + 2 * n, n);   // q̇
  mju_copy(xdot + 2 * n, data.a.data(), n);
}

void AccelerationJacobian(const ElasticJointModel& model, ElasticJointData& data,
                          const double* x, Eigen::VectorXd& a, Eigen::MatrixXd& A) {
  if (model.exact_derivatives && model.taped_acceleration) {
    return model.taped_acceleration->Jacobian(x, a, A, data.tape_work);
  }
  const int n = model.n;
  const double eps = model.fd_step;
  A.resize(n, 3 * n);
  Eigen::VectorXd q(n), qd(n);
  mju_copy(q.data(), x + n, n);
  mju_copy(qd.data(), x + 2 * n, n);
  const double* theta = x;

  // nominal point; ∂a/∂θ = M⁻¹K exactly
  SetConfiguration(model, data, q.data());
  AccelerationAtConfiguration(model, data, theta, qd.data());
  a = data.a;
  A.leftCols(n) = data.MinvK;

  // ∂a/∂q̇: same configuration, velocity stage only
  for (int j = 0; j < n; ++j) {
    const double v0 = qd[j];
    qd[j] = v0 + eps;
    AccelerationAtConfiguration(model, data, theta, qd.data());
    A.col(2 * n + j) = data.a;
    qd[j] = v0 - eps;
    AccelerationAtConfiguration(model, data, theta, qd.data());
    A.col(2 * n + j) -= data.a;
    A.col(2 * n + j) /= 2 * eps;
    qd[j] = v0;
  }

  // ∂a/∂q: a new position stage per perturbation
  for (int j = 0; j < n; ++j) {
    const double q0 = q[j];
    q[j] = q0 + eps;
    SetConfiguration(model, data, q.data());
    AccelerationAtConfiguration(model, data, theta, qd.data());
    A.col(n + j) = data.a;
    q[j] = q0 - eps;
    SetConfiguration(model, data, q.data());
    AccelerationAtConfiguration(model, data, theta, qd.data());
    A.col(n + j) -= data.a;
    A.col(n + j) /= 2 * eps;
    q[j] = q0;
  }
}

void AccelerationHessian(const ElasticJointModel& model, ElasticJointData& data,
                         const double* x, const double* mu, Eigen::MatrixXd& H) {
  if (model.exact_derivatives && model.taped_acceleration) {
    return model.taped_acceleration->Hessian(x, mu, H, data.tape_work);
  }
  const int n = model.n;
  const double dq = model.fd2_step;
  const double dv = 1e-2;  // a is quadratic in q̇: its second differences are exact at any step
  H.setZero(3 * n, 3 * n);
  Eigen::Map<const Eigen::VectorXd> mu_vec(mu, n);
  const double* theta = x;
  Eigen::VectorXd q(n), qd(n);
  mju_copy(q.data(), x + n, n);
  mju_copy(qd.data(), x + 2 * n, n);

  // phi(q̇') = μᵀ a(θ, q_current, q̇') at the configuration last set
  auto phi = [&](const Eigen::VectorXd& v) {
    AccelerationAtConfiguration(model, data, theta, v.data());
    return mu_vec.dot(data.a);
  };
  auto shifted = [](Eigen::VectorXd v, int i, double si, int j, double sj) {
    v[i] += si;
    if (j >= 0) v[j] += sj;
    return v;
  };

  // q̇q̇ block at the nominal configuration
  SetConfiguration(model, data, q.data());
  const double phi0 = phi(qd);
  for (int i = 0; i < n; ++i) {
    H(2 * n + i, 2 * n + i) =
        (phi(shifted(qd, i, dv, -1, 0)) - 2 * phi0 + phi(shifted(qd, i, -dv, -1, 0))) / (dv * dv);
    for (int j = 0; j < i; ++j) {
      H(2 * n + i, 2 * n + j) =
          (phi(shifted(qd, i, dv, j, dv)) - phi(shifted(qd, i, dv, j, -dv)) -
           phi(shifted(qd, i, -dv, j, dv)) + phi(shifted(qd, i, -dv, j, -dv))) / (4 * dv * dv);
    }
  }

  // per q_i: diagonal qq, θq (from M⁻¹K at q ± dq e_i, exact in θ) and qq̇ entries
  Eigen::VectorXd g_theta[2], phi_v[2][2];
  double phi_q[2];
  for (int i = 0; i < n; ++i) {
    for (int s = 0; s < 2; ++s) {
      SetConfiguration(model, data, shifted(q, i, s == 0 ? dq : -dq, -1, 0).data());
      phi_q[s] = phi(qd);
      g_theta[s] = data.MinvK.transpose() * mu_vec;  // ∂(μᵀa)/∂θ = (M⁻¹K)ᵀ μ
      phi_v[s][0].resize(n);
      phi_v[s][1].resize(n);
      for (int j = 0; j < n; ++j) {
        phi_v[s][0][j] = phi(shifted(qd, j, dq, -1, 0));
        phi_v[s][1][j] = phi(shifted(qd, j, -dq, -1, 0));
      }
    }
    H(n + i, n + i) = (phi_q[0] - 2 * phi0 + phi_q[1]) / (dq * dq);
    for (int j = 0; j < n; ++j) {
      H(n + i, j) = (g_theta[0][j] - g_theta[1][j]) / (2 * dq);
      H(2 * n + j, n + i) =
          (phi_v[0][0][j] - phi_v[0][1][j] - phi_v[1][0][j] + phi_v[1][1][j]) / (4 * dq * dq);
    }
  }

  // off-diagonal qq entries: four configurations each
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) {
      double sum = 0;
      for (int si = -1; si <= 1; si += 2) {
        for (int sj = -1; sj <= 1; sj += 2) {
          SetConfiguration(model, data, shifted(q, i, si * dq, j, sj * dq).data());
          sum += si * sj * phi(qd);
        }
      }
      H(n + i, n + j) = sum / (4 * dq * dq);
    }
  }

  // mirror the lower triangle
  H.triangularView<Eigen::StrictlyUpper>() = H.transpose().triangularView<Eigen::StrictlyUpper>();
}

Eigen::Vector3d EeVelocity(const ElasticJointModel& model, ElasticJointData& data,
                           const double* q, const double* qd) {
  SetConfiguration(model, data, q);
  // MuJoCo writes the 3 x nv Jacobian row-major
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> J(3, model.n);
  mj_jacSite(model.m, data.d.get(), J.data(), nullptr, model.site);
  return J * Eigen::Map<const Eigen::VectorXd>(qd, model.n);
}

Eigen::VectorXd BalancedTheta(const ElasticJointModel& model, ElasticJointData& data,
                              const Eigen::VectorXd& q0) {
  // Eq. (8) at rest: g(q0) + K(q0 − θ0) = 0
  return q0 + model.K.lu().solve(GravityTorque(model.m, data.d.get(), q0));
}

}  // namespace xstiff
