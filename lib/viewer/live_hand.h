// The person at the mouse as an interaction of the run: while a body is grabbed, a spring-damper
// pulls the grabbed point x toward the point under the cursor x*,
//   F* = k·(x* − x) − c·ẋ,  |F*| ≤ F_max,
// and the hand's force follows it no faster than a hand does, |F[k] − F[k−1]| ≤ r·Δt (after a
// release, F* = 0: the force runs down to exactly zero). A step of force would be a jerk no
// robot takes: the Panda's interface aborts on it (robot/command_limits.h), as libfranka does.
// F enters the run as every scripted hand does (Jᵀ·F into τ_ext and the robot, the
// f_ext:x|y|z columns). Each tick's force is also kept as a replay row (scenario/replay_file.h)
// when it changes, so the trial replays through `- replay: {file: …}` bit for bit.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "interaction/interaction.h"
#include "scenario/interaction_spec.h"

namespace xstiff {

struct HandSpring {
  // The virtual system is soft (K = 10·M: about 30 N/m at the flange), so the hand is too: a
  // drag of 10 cm pulls with 6 N, and the Panda's limits (velocity, acceleration, jerk) hold
  // for a calm hand; a hard one ends the run as the real robot's reflex would.
  double stiffness = 60;   // N/m
  double damping = 5;      // N·s/m, on the grabbed point's velocity
  double max_force = 20;   // N (the paper's push peaks at 15 N, fig03_04_push.yaml)
  double max_rate = 200;   // N/s: the paper's 15 N half-sine push rises at up to 15π/0.2 = 236 N/s
};

class LiveHand : public HandInteraction {
 public:
  explicit LiveHand(HandSpring spring = {}) : spring_(spring) {}

  // Between ticks, from the input handlers: grab `body` at `point` (its frame, m), move the
  // target x* (world, m), let go. A body without a name cannot be written in a replay row:
  // Grab refuses it (false), as it does the world body.
  bool Grab(const mjModel* m, int body, const Eigen::Vector3d& point, const Eigen::Vector3d& target);
  void MoveTarget(const Eigen::Vector3d& target) { target_ = target; }
  void Release() { grabbed_ = false; }
  bool grabbed() const { return grabbed_; }
  int body() const { return body_; }
  const Eigen::Vector3d& target() const { return target_; }
  const Eigen::Vector3d& last_force() const { return last_force_; }  // N, of the last tick

  std::string Name() const override { return kHandName; }
  void Apply(const InteractionContext& c, InteractionOutput& out) override;

  // The rows so far: one per tick at which (body, point, F) changed.
  const std::vector<ReplayRow>& rows() const { return rows_; }

 private:
  void Keep(const mjModel* m, double t, const Eigen::Vector3d& force);

  HandSpring spring_;
  bool grabbed_ = false;
  double last_time_ = -1;  // s, of the last tick; −1 before the first
  int body_ = -1;
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero(), target_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_force_ = Eigen::Vector3d::Zero();
  std::vector<ReplayRow> rows_;
  std::vector<mjtNum> jacp_;
};

}  // namespace xstiff
