// Objective, defects and derivatives of the transcribed throw, evaluated point by point.
#include "ocp/throw_transcription.h"

#include <cmath>

#include "common/errors.h"

namespace xstiff {

namespace {

constexpr double kInf = 1e20;            // Ipopt treats |bound| ≥ 1e19 as none
constexpr double kObjectiveStep = 1e-6;  // central differences of J (rad, rad/s)
constexpr double kObjectiveStep2 = 1e-4; // second differences of J
constexpr double kObjectiveGradientStep = 1e-5;  // differences of the exact gradient of J

}  // namespace

ThrowTranscription::ThrowTranscription(const ThrowProblem& problem,
                                       const ElasticJointModel& model)
    : problem_(problem), model_(model), data_(MakeElasticJointData(model)) {
  const int n = model.n;
  layout_.n = n;
  layout_.N = problem.N;
  layout_.motor = problem.motor.has_value();
  layout_.ns = problem.vsa ? problem.vsa->ns() : 0;
  if (problem.vsa) {
    if (!model.exact_derivatives) {
      throw InputError("optimal control: a variable stiffness (vsa) needs exact derivatives, a tree of hinge and "
                       "slide joints (" + model.derivatives_note + ")");
    }
    vsa_tape_ = std::make_shared<TapedAcceleration>(model.tree, problem.vsa->basis);
  }
  if (problem.motor) motor_row_ = MakeMotorRow(problem.motor->B, problem.K);
  h_ = problem.T / problem.N;
  if (problem_.objective == ObjectiveKind::kDirection) problem_.direction.normalize();

  x_init_.setZero(layout_.nx());  // at rest: q̇ = 0 (and θ̇ = 0)
  x_init_.head(n) = BalancedTheta(model, data_, problem.q0);
  x_init_.segment(n, n) = problem.q0;
  if (problem.vsa) x_init_.tail(layout_.ns) = problem.vsa->s0;  // K(s0) = K: θ0 as without vsa

  // joint ranges: the problem's, else the model's limited joints
  q_min_ = Eigen::VectorXd::Constant(n, -kInf);
  q_max_ = Eigen::VectorXd::Constant(n, kInf);
  const mjModel* m = model.m;
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;
    q_min_[m->jnt_dofadr[j]] = m->jnt_range[2 * j];
    q_max_[m->jnt_dofadr[j]] = m->jnt_range[2 * j + 1];
  }
  if (problem.q_min.size() == n) q_min_ = problem.q_min;
  if (problem.q_max.size() == n) q_max_ = problem.q_max;
  qd_max_ = problem.qd_max.size() == n ? problem.qd_max : Eigen::VectorXd::Constant(n, kInf);

  points_.resize(layout_.NumPoints());
  hess_blocks_.resize(layout_.NumPoints());
}

void ThrowTranscription::Bounds(double* z_l, double* z_u) const {
  const int n = layout_.n;
  for (int j = 0; j < layout_.NumPoints(); ++j) {
    for (int i = 0; i < n; ++i) {
      z_l[layout_.Var(j, i)] = -kInf;  // θ
      z_u[layout_.Var(j, i)] = kInf;
      z_l[layout_.Var(j, n + i)] = q_min_[i];
      z_u[layout_.Var(j, n + i)] = q_max_[i];
      z_l[layout_.Var(j, 2 * n + i)] = -qd_max_[i];  // q̇
      z_u[layout_.Var(j, 2 * n + i)] = qd_max_[i];
      const int theta_rate = problem_.motor ? 3 * n + i : layout_.nx() + i;  // the state θ̇ with motors, else u
      z_l[layout_.Var(j, theta_rate)] = -problem_.theta_dot_max;
      z_u[layout_.Var(j, theta_rate)] = problem_.theta_dot_max;
      if (problem_.motor) {
        z_l[layout_.Var(j, 4 * n + i)] = -problem_.motor->tau_max[i];  // u = τ
        z_u[layout_.Var(j, 4 * n + i)] = problem_.motor->tau_max[i];
      }
    }
    for (int c = 0; c < layout_.ns; ++c) {  // variable stiffness: s_min ≤ s ≤ s_max, |w| ≤ w_max
      z_l[layout_.Var(j, layout_.sx() + c)] = problem_.vsa->s_min[c];
      z_u[layout_.Var(j, layout_.sx() + c)] = problem_.vsa->s_max[c];
      z_l[layout_.Var(j, layout_.wx() + c)] = -problem_.vsa->w_max;
      z_u[layout_.Var(j, layout_.wx() + c)] = problem_.vsa->w_max;
    }
  }
  // the initial state is fixed: at rest at q0, springs balancing gravity
  for (int c = 0; c < layout_.nx(); ++c) z_l[layout_.Var(0, c)] = z_u[layout_.Var(0, c)] = x_init_[c];
}

double ThrowTranscription::ObjectiveAt(const Eigen::VectorXd& qqd) {
  const int n = layout_.n;
  const Eigen::Vector3d v = EeVelocity(model_, data_, qqd.data(), qqd.data() + n);
  switch (problem_.objective) {
    case ObjectiveKind::kSpeed: return -v.norm();
    case ObjectiveKind::kSpeedSquared: return -v.squaredNorm();
    case ObjectiveKind::kDirection: return -problem_.direction.dot(v);
  }
  return 0;
}

bool ThrowTranscription::ExactObjectiveGradient(const Eigen::VectorXd& qqd, Eigen::VectorXd& grad) {
  if (!model_.exact_derivatives || !model_.taped_site) return false;
  Eigen::Vector3d v;
  model_.taped_site->Jacobian(qqd.data(), v, site_jacobian_, data_.tape_work);
  Eigen::Vector3d g;  // ∇s over v
  switch (problem_.objective) {
    case ObjectiveKind::kSpeed: {
      const double speed = v.norm();
      if (!(speed > 1e-12)) return false;  // at rest ‖v‖ has no gradient
      g = v / speed;
      break;
    }
    case ObjectiveKind::kSpeedSquared: g = 2 * v; break;
    case ObjectiveKind::kDirection: g = problem_.direction; break;
  }
  grad = -site_jacobian_.transpose() * g;  // J = −s(v(y)): ∇J = −vᵧᵀ ∇s
  return true;
}

double ThrowTranscription::Objective(const double* z) {
  const int n = layout_.n;
  return ObjectiveAt(Eigen::Map<const Eigen::VectorXd>(z + layout_.Var(2 * problem_.N, n), 2 * n));
}

void ThrowTranscription::ObjectiveGradient(const double* z, double* grad) {
  const int n = layout_.n;
  const int last = layout_.Var(2 * problem_.N, n);  // [q, q̇] of the final point
  Eigen::Map<Eigen::VectorXd>(grad, layout_.NumVariables()).setZero();
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(z + last, 2 * n);
  Eigen::VectorXd exact_grad;
  if (ExactObjectiveGradient(y, exact_grad)) {
    Eigen::Map<Eigen::VectorXd>(grad + last, 2 * n) = exact_grad;
    return;
  }
  for (int i = 0; i < 2 * n; ++i) {
    const double y0 = y[i];
    y[i] = y0 + kObjectiveStep;
    const double plus = ObjectiveAt(y);
    y[i] = y0 - kObjectiveStep;
    const double minus = ObjectiveAt(y);
    y[i] = y0;
    grad[last + i] = (plus - minus) / (2 * kObjectiveStep);
  }
}

void ThrowTranscription::EvaluatePoints(const double* z, bool with_jacobian) {
  const int n = layout_.n;
  for (int j = 0; j < layout_.NumPoints(); ++j) {
    const double* w = z + layout_.Var(j, 0);
    PointDynamics& p = points_[j];
    p.xdot.resize(layout_.nx());
    if (vsa_tape_) {
      // x = [θ, q, q̇, s], u = [θ̇, w]: f = [θ̇; q̇; a(θ, q, q̇, s); w]
      if (with_jacobian) {
        vsa_tape_->Jacobian(w, a_, p.A, data_.tape_work);
      } else {
        vsa_tape_->Value(w, a_, data_.tape_work);
      }
      p.xdot << Eigen::Map<const Eigen::VectorXd>(w + layout_.nx(), n), Eigen::Map<const Eigen::VectorXd>(w + 2 * n, n),
          a_, Eigen::Map<const Eigen::VectorXd>(w + layout_.wx(), layout_.ns);
      continue;
    }
    if (with_jacobian) {
      AccelerationJacobian(model_, data_, w, a_, p.A);
      p.xdot.head(3 * n) << Eigen::Map<const Eigen::VectorXd>(w + 3 * n, n),
          Eigen::Map<const Eigen::VectorXd>(w + 2 * n, n), a_;
    } else {
      Dynamics(model_, data_, w, w + 3 * n, p.xdot.data());  // θ̇ = w[3n..4n): u, or the state with motors
    }
    if (problem_.motor) p.xdot.tail(n) = MotorAcceleration(motor_row_, w, w + n, w + 4 * n);
  }
}

void ThrowTranscription::Constraints(const double* z, double* c) {
  EvaluatePoints(z, false);
  HermiteSimpsonDefects(layout_, h_, z, points_, c);
}

void ThrowTranscription::JacobianStructure(int* iRow, int* jCol) const {
  HermiteSimpsonJacobian(layout_, h_, nullptr, iRow, jCol, nullptr);
}

void ThrowTranscription::JacobianValues(const double* z, double* values) {
  EvaluatePoints(z, true);
  HermiteSimpsonJacobian(layout_, h_, &points_, nullptr, nullptr, values,
                         problem_.motor ? &motor_row_.jacobian : nullptr);
}

void ThrowTranscription::HessianStructure(int* iRow, int* jCol) const {
  HermiteSimpsonHessian(layout_, nullptr, iRow, jCol, nullptr);
}

void ThrowTranscription::HessianValues(const double* z, double sigma, const double* lambda,
                                       double* values) {
  const std::vector<Eigen::VectorXd> mu = AccelerationWeights(layout_, h_, lambda);
  for (int j = 0; j < layout_.NumPoints(); ++j) {
    if (vsa_tape_) {
      vsa_tape_->Hessian(z + layout_.Var(j, 0), mu[j].data(), hess_blocks_[j], data_.tape_work);
    } else {
      AccelerationHessian(model_, data_, z + layout_.Var(j, 0), mu[j].data(), hess_blocks_[j]);
    }
  }
  if (sigma != 0) AddObjectiveHessian(z, sigma, hess_blocks_[2 * problem_.N]);
  HermiteSimpsonHessian(layout_, &hess_blocks_, nullptr, nullptr, values);
}

void ThrowTranscription::AddObjectiveHessian(const double* z, double sigma, Eigen::MatrixXd& H) {
  // σ ∇²J on the [q, q̇] entries of the final point's block
  const int n = layout_.n;
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(z + layout_.Var(2 * problem_.N, n), 2 * n);
  // central differences of the exact gradient: truncation ~step² ≈ 1e-10, round-off ~1e-16/step
  Eigen::VectorXd g_plus, g_minus;
  if (ExactObjectiveGradient(y, g_plus)) {
    Eigen::MatrixXd hess(2 * n, 2 * n);
    bool exact = true;
    for (int i = 0; i < 2 * n && exact; ++i) {
      Eigen::VectorXd yp = y, ym = y;
      yp[i] += kObjectiveGradientStep;
      ym[i] -= kObjectiveGradientStep;
      exact = ExactObjectiveGradient(yp, g_plus) && ExactObjectiveGradient(ym, g_minus);
      if (exact) hess.col(i) = (g_plus - g_minus) / (2 * kObjectiveGradientStep);
    }
    if (exact) {
      H.block(n, n, 2 * n, 2 * n) += sigma * 0.5 * (hess + hess.transpose());  // [q, q̇] (s follows with vsa)
      return;
    }
  }
  const double d = kObjectiveStep2;
  const double f0 = ObjectiveAt(y);
  auto at = [&](int i, double si, int k, double sk) {
    Eigen::VectorXd yy = y;
    yy[i] += si;
    yy[k] += sk;
    return ObjectiveAt(yy);
  };
  for (int i = 0; i < 2 * n; ++i) {
    H(n + i, n + i) += sigma * (at(i, d, i, 0) - 2 * f0 + at(i, -d, i, 0)) / (d * d);
    for (int k = 0; k < i; ++k) {
      const double hik =
          (at(i, d, k, d) - at(i, d, k, -d) - at(i, -d, k, d) + at(i, -d, k, -d)) / (4 * d * d);
      H(n + i, n + k) += sigma * hik;
      H(n + k, n + i) += sigma * hik;
    }
  }
}

double ThrowTranscription::EeSpeed(const double* z) {
  const int n = layout_.n;
  const double* w = z + layout_.Var(2 * problem_.N, 0);
  return EeVelocity(model_, data_, w + n, w + 2 * n).norm();
}

double ThrowTranscription::MaxDefect(const double* z) {
  Eigen::VectorXd c(layout_.NumConstraints());
  Constraints(z, c.data());
  return c.size() ? c.cwiseAbs().maxCoeff() : 0.0;
}

Eigen::VectorXd ThrowTranscription::Pack(const Trajectory& traj) const {
  const int nu = layout_.nu(), nx = layout_.nx();
  XSTIFF_CHECK(traj.x.rows() == layout_.NumPoints() && traj.x.cols() == nx);
  XSTIFF_CHECK(traj.u.rows() == layout_.NumPoints() && traj.u.cols() == nu);
  Eigen::VectorXd z(layout_.NumVariables());
  for (int j = 0; j < layout_.NumPoints(); ++j) {
    z.segment(layout_.Var(j, 0), nx) = traj.x.row(j).transpose();
    z.segment(layout_.Var(j, nx), nu) = traj.u.row(j).transpose();
  }
  return z;
}

Trajectory ThrowTranscription::Unpack(const double* z) const {
  const int nu = layout_.nu(), nx = layout_.nx(), points = layout_.NumPoints();
  Trajectory traj;
  traj.time.resize(points);
  traj.x.resize(points, nx);
  traj.u.resize(points, nu);
  for (int j = 0; j < points; ++j) {
    traj.time[j] = j * h_ / 2;
    traj.x.row(j) = Eigen::Map<const Eigen::VectorXd>(z + layout_.Var(j, 0), nx).transpose();
    traj.u.row(j) = Eigen::Map<const Eigen::VectorXd>(z + layout_.Var(j, nx), nu).transpose();
  }
  return traj;
}

}  // namespace xstiff
