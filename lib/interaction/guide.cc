// guide: the human hand as a spring-damper pulling a site toward a moving target x*(t):
//   F = e(t)·(k·(x* − x) + c·(ẋ* − ẋ)),  e the fade-in/out envelope,
// ellipse: x* = c + a·cos φ·u + b·sin φ·v, φ = 2π(t − start)/period, released after `cycles`
// (§3.3 "hand-guiding along an elliptical curve"); line: x* = x(start) + s(t)·offset with
// s = ½(1 − cos(π(t − start)/draw)) up to 1, held, then let go (§3.1, the slingshot).
#include <cmath>

#include "common/errors.h"
#include "interaction/interaction.h"
#include "model/model.h"

namespace xstiff {
namespace {

// the plane's two world axes (u, v), in the order of its name
void PlaneAxes(GuidePlane plane, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  switch (plane) {
    case GuidePlane::kXY: u = Eigen::Vector3d::UnitX(); v = Eigen::Vector3d::UnitY(); return;
    case GuidePlane::kXZ: u = Eigen::Vector3d::UnitX(); v = Eigen::Vector3d::UnitZ(); return;
    case GuidePlane::kYZ: u = Eigen::Vector3d::UnitY(); v = Eigen::Vector3d::UnitZ(); return;
  }
}

class Guide : public Interaction {
 public:
  Guide(const mjModel* m, const GuideSpec& spec) : spec_(spec) {
    site_ = RequireSite(m, spec.site);
    body_ = m->site_bodyid[site_];
    PlaneAxes(spec.plane, u_, v_);
    end_ = spec.start + (spec.path == GuidePath::kEllipse ? spec.cycles * spec.period : spec.draw + spec.hold);
  }

  std::string Name() const override { return "guide " + spec_.site + " (" + NameOf(kGuidePathNames, spec_.path) + ")"; }

  void Apply(const InteractionContext& c, InteractionOutput& out) override {
    const double t = c.d->time;
    if (t < spec_.start) return;
    const Eigen::Vector3d x(c.d->site_xpos + 3 * site_);
    if (std::isnan(began_)) {
      began_ = t;
      start_point_ = x;
      centre_ = spec_.centre ? Eigen::Vector3d(spec_.centre->data()) : Eigen::Vector3d(x - spec_.semi_axes[0] * u_);
      Log(out, t, "takes hold");
    }
    if (t > end_) {
      if (std::isnan(ended_)) {
        ended_ = end_;
        Log(out, end_, "releases");
      }
      return;
    }
    Eigen::Vector3d target, target_velocity;
    Target(t - spec_.start, target, target_velocity);
    const Eigen::Vector3d xd = PointVelocity(c.m, c.d, body_, x, jacp_);
    const double e = Envelope(t, spec_.start, end_, spec_.ramp);
    const Eigen::Vector3d force = e * (spec_.stiffness * (target - x) + spec_.damping * (target_velocity - xd));
    AddPointForce(c.m, c.d, body_, x, force, jacp_, out.tau);
    out.force += force;
  }

 private:
  // x*(τ) and ẋ*(τ), τ = t − start
  void Target(double tau, Eigen::Vector3d& x, Eigen::Vector3d& xd) const {
    if (spec_.path == GuidePath::kEllipse) {
      const double w = 2 * M_PI / spec_.period, phi = w * tau;
      const double a = spec_.semi_axes[0], b = spec_.semi_axes[1];
      x = centre_ + a * std::cos(phi) * u_ + b * std::sin(phi) * v_;
      xd = w * (-a * std::sin(phi) * u_ + b * std::cos(phi) * v_);
      return;
    }
    const Eigen::Vector3d offset(spec_.offset.data());
    if (tau >= spec_.draw) {
      x = start_point_ + offset;
      xd.setZero();
      return;
    }
    const double s = 0.5 * (1 - std::cos(M_PI * tau / spec_.draw));
    x = start_point_ + s * offset;
    xd = 0.5 * M_PI / spec_.draw * std::sin(M_PI * tau / spec_.draw) * offset;
  }

  GuideSpec spec_;
  int site_ = -1, body_ = -1;
  Eigen::Vector3d u_, v_, centre_, start_point_;
  double end_ = 0;  // s, release
  std::vector<mjtNum> jacp_;
};

}  // namespace

std::unique_ptr<Interaction> MakeGuide(const mjModel* m, const GuideSpec& spec) { return std::make_unique<Guide>(m, spec); }

}  // namespace xstiff
