#include "viewer/live_hand.h"

namespace xstiff {

bool LiveHand::Grab(const mjModel* m, int body, const Eigen::Vector3d& point, const Eigen::Vector3d& target) {
  if (body <= 0 || body >= m->nbody || mj_id2name(m, mjOBJ_BODY, body) == nullptr) return false;
  grabbed_ = true;
  body_ = body;
  point_ = point;
  target_ = target;
  return true;
}

void LiveHand::Apply(const InteractionContext& c, InteractionOutput& out) {
  const double t = c.d->time;
  const double dt = last_time_ < 0 ? 0 : t - last_time_;
  last_time_ = t;
  if (body_ < 0) return;  // never grabbed yet
  Eigen::Vector3d wanted = Eigen::Vector3d::Zero();
  const Eigen::Vector3d x = BodyPointInWorld(c.d, body_, point_.data());
  if (grabbed_) {
    const Eigen::Vector3d xd = PointVelocity(c.m, c.d, body_, x, jacp_);
    wanted = spring_.stiffness * (target_ - x) - spring_.damping * xd;
    const double norm = wanted.norm();
    if (norm > spring_.max_force) wanted *= spring_.max_force / norm;
  }
  // the force follows at most max_rate; F + (0 − F) is exactly 0, so a let-go ends at zero
  Eigen::Vector3d change = wanted - last_force_;
  const double most = spring_.max_rate * dt, size = change.norm();
  if (size > most) change *= most / size;
  const Eigen::Vector3d force = size > most ? Eigen::Vector3d(last_force_ + change) : wanted;
  Keep(c.m, t, force);
  last_force_ = force;
  if (!HandForceActs(force)) {
    NoteLetGo(out, t);
    return;
  }
  NoteHold(out, t);
  AddPointForce(c.m, c.d, body_, x, force, jacp_, out.tau);
  out.force += force;
}

void LiveHand::Keep(const mjModel* m, double t, const Eigen::Vector3d& force) {
  ReplayRow row;
  row.time = t;
  row.force = {force[0], force[1], force[2]};
  if (HandForceActs(force)) {
    row.body = mj_id2name(m, mjOBJ_BODY, body_);
    row.point = {point_[0], point_[1], point_[2]};
  } else if (rows_.empty() || !HandForceActs(Eigen::Vector3d(rows_.back().force.data()))) {
    return;  // not holding, and nothing to let go of
  } else {
    row.body = rows_.back().body;  // the let-go: the body it held, no force
    row.point = rows_.back().point;
  }
  if (!rows_.empty() && rows_.back().body == row.body && rows_.back().point == row.point && rows_.back().force == row.force) return;
  rows_.push_back(row);
}

}  // namespace xstiff
