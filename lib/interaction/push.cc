// push: F(t) = peak·p(s)·d at a site (or body origin), s = (t − start)/duration ∈ [0, 1],
// p = sin(πs) (half_sine) or 1 (constant); d the unit direction. Paper §3.2.
#include <cmath>

#include "common/errors.h"
#include "interaction/interaction.h"
#include "model/model.h"

namespace xstiff {
namespace {

class Push : public Interaction {
 public:
  Push(const mjModel* m, const PushSpec& spec) : spec_(spec), direction_(spec.direction.data()) {
    if (!spec.body.empty()) {
      body_ = mj_name2id(m, mjOBJ_BODY, spec.body.c_str());
      if (body_ < 0) throw InputError("push.body: unknown body '" + spec.body + "'");
    } else {
      site_ = RequireSite(m, spec.site);
      body_ = m->site_bodyid[site_];
    }
    direction_.normalize();
  }

  std::string Name() const override { return "push " + (site_ >= 0 ? spec_.site : spec_.body); }

  void Apply(const InteractionContext& c, InteractionOutput& out) override {
    const double t = c.d->time, t1 = spec_.start + spec_.duration;
    if (t < spec_.start) return;
    if (t > t1) {
      if (std::isnan(ended_)) {
        ended_ = t1;
        Log(out, t1, "ends");
      }
      return;
    }
    if (std::isnan(began_)) {
      began_ = t;
      Log(out, t, "starts");
    }
    const double s = (t - spec_.start) / spec_.duration;
    const double profile = spec_.profile == PushProfile::kHalfSine ? std::sin(M_PI * s) : 1.0;
    const Eigen::Vector3d force = spec_.peak * profile * direction_;
    const Eigen::Vector3d point(site_ >= 0 ? c.d->site_xpos + 3 * site_ : c.d->xpos + 3 * body_);
    AddPointForce(c.m, c.d, body_, point, force, jacp_, out.tau);
    out.force += force;
  }

 private:
  PushSpec spec_;
  Eigen::Vector3d direction_;
  int site_ = -1, body_ = -1;
  std::vector<mjtNum> jacp_;
};

}  // namespace

std::unique_ptr<Interaction> MakePush(const mjModel* m, const PushSpec& spec) { return std::make_unique<Push>(m, spec); }

}  // namespace xstiff
