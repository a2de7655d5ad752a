#include "interaction/interaction.h"

#include <cmath>

#include "common/errors.h"

namespace xstiff {

std::unique_ptr<Interaction> MakePush(const mjModel* m, const PushSpec& spec);
std::unique_ptr<Interaction> MakeGuide(const mjModel* m, const GuideSpec& spec);
std::unique_ptr<Interaction> MakeHold(const mjModel* m, const HoldSpec& spec);
std::unique_ptr<Interaction> MakeReplay(const mjModel* m, const ReplaySpec& spec);

namespace {

struct Factory {
  const mjModel* m;
  std::unique_ptr<Interaction> operator()(const PushSpec& s) const { return MakePush(m, s); }
  std::unique_ptr<Interaction> operator()(const GuideSpec& s) const { return MakeGuide(m, s); }
  std::unique_ptr<Interaction> operator()(const HoldSpec& s) const { return MakeHold(m, s); }
  std::unique_ptr<Interaction> operator()(const ReplaySpec& s) const { return MakeReplay(m, s); }
};

}  // namespace

std::unique_ptr<Interaction> MakeInteraction(const mjModel* m, const InteractionSpec& spec) {
  return std::visit(Factory{m}, spec);
}

double Envelope(double t, double t0, double t1, double ramp) {
  if (t < t0 || t > t1) return 0;
  if (ramp <= 0) return 1;
  const double s = std::min({1.0, (t - t0) / ramp, (t1 - t) / ramp});
  return 0.5 * (1 - std::cos(M_PI * s));
}

void AddPointForce(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& point,
                   const Eigen::Vector3d& force, std::vector<mjtNum>& jacp, Eigen::VectorXd& tau) {
  jacp.resize(3 * m->nv);
  mj_jac(m, d, jacp.data(), nullptr, point.data(), body);
  for (int i = 0; i < m->nv; ++i) tau[i] += jacp[i] * force[0] + jacp[m->nv + i] * force[1] + jacp[2 * m->nv + i] * force[2];
}

Eigen::Vector3d BodyPointInWorld(const mjData* d, int body, const double* point) {
  mjtNum x[3];
  mju_rotVecMat(x, point, d->xmat + 9 * body);  // as MuJoCo places a site: R·p, then + x_body
  mju_addTo3(x, d->xpos + 3 * body);
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

bool HandForceActs(const Eigen::Vector3d& force) { return force[0] != 0 || force[1] != 0 || force[2] != 0; }

void HandInteraction::NoteHold(InteractionOutput& out, double t) {
  if (holding_) return;
  holding_ = true;
  if (std::isnan(began_)) began_ = t;
  Log(out, t, "takes hold");
}

void HandInteraction::NoteLetGo(InteractionOutput& out, double t) {
  if (!holding_) return;
  holding_ = false;
  ended_ = t;
  Log(out, t, "lets go");
}

Eigen::Vector3d PointVelocity(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& point,
                              std::vector<mjtNum>& jacp) {
  jacp.resize(3 * m->nv);
  mj_jac(m, d, jacp.data(), nullptr, point.data(), body);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int r = 0; r < 3; ++r) {
    for (int i = 0; i < m->nv; ++i) v[r] += jacp[r * m->nv + i] * d->qvel[i];
  }
  return v;
}

}  // namespace xstiff
