// replay: a recorded hand, row by row (scenario/replay_file.h). At a tick of time t the row
// in force is the last one with row.time ≤ t; its force F (world) acts at its point p (body
// frame), x = x_body + R_body·p, as τ += Jᵀ(x)·F, the way a push does. A zero force is a hand
// that let go: nothing is added. The live hand of `xstiff view` (lib/viewer/live_hand.h) logs
// the same name and events, so a recorded trial and its replay write the same warnings.
#include <cmath>

#include "common/errors.h"
#include "interaction/interaction.h"

namespace xstiff {
namespace {

class Replay : public HandInteraction {
 public:
  Replay(const mjModel* m, const ReplaySpec& spec) : rows_(spec.rows) {
    for (const ReplayRow& row : rows_) {
      const int body = mj_name2id(m, mjOBJ_BODY, row.body.c_str());
      if (body < 0) throw InputError(spec.file + ": replay row: unknown body '" + row.body + "'");
      bodies_.push_back(body);
    }
  }

  std::string Name() const override { return kHandName; }

  void Apply(const InteractionContext& c, InteractionOutput& out) override {
    const double t = c.d->time;
    while (next_ < rows_.size() && rows_[next_].time <= t) ++next_;
    if (next_ == 0) return;
    const ReplayRow& row = rows_[next_ - 1];
    const Eigen::Vector3d force(row.force.data());
    if (!HandForceActs(force)) {
      NoteLetGo(out, t);
      return;
    }
    NoteHold(out, t);
    AddPointForce(c.m, c.d, bodies_[next_ - 1], BodyPointInWorld(c.d, bodies_[next_ - 1], row.point.data()), force, jacp_,
                  out.tau);
    out.force += force;
  }

 private:
  std::vector<ReplayRow> rows_;
  std::vector<int> bodies_;
  size_t next_ = 0;  // the first row not yet in force
  std::vector<mjtNum> jacp_;
};

}  // namespace

std::unique_ptr<Interaction> MakeReplay(const mjModel* m, const ReplaySpec& spec) { return std::make_unique<Replay>(m, spec); }

}  // namespace xstiff
