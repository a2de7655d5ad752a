// The virtual human of paper §3: each interaction adds joint torques to the robot at every
// control tick (a Cartesian force F at a point enters as Jᵀ·F, exactly what MuJoCo would do with
// xfrc_applied) and logs what it did and when. The same torques are what the robot "measures"
// as τ_ext. Kinds: push (push.cc), guide (guide.cc), hold (hold.cc), replay (replay.cc);
// MakeInteraction picks one.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scenario/interaction_spec.h"

namespace xstiff {

struct InteractionEvent {
  double time = 0;   // s
  std::string what;  // "push ee starts", "hold joint2 grabs at q = … (zero_crossing of joint2)"
};

// What an interaction may read at a tick: the state after mj_step1 (kinematics valid).
struct InteractionContext {
  const mjModel* m = nullptr;
  const mjData* d = nullptr;
  const Eigen::VectorXd* q_equilibrium = nullptr;  // (nv) rad: q̂0 on active joints, q(0) elsewhere
};

// What interactions add at a tick.
struct InteractionOutput {
  Eigen::VectorXd tau;            // (nv) N·m, joint torques of all interactions
  Eigen::Vector3d force;          // N, sum of the Cartesian forces (the f_ext columns)
  std::vector<InteractionEvent> events;
  void Clear() {
    tau.setZero();
    force.setZero();
  }
};

class Interaction {
 public:
  virtual ~Interaction() = default;
  // Adds this tick's torques and force into out (never overwrites) and appends its events.
  virtual void Apply(const InteractionContext& c, InteractionOutput& out) = 0;
  virtual std::string Name() const = 0;  // "push ee", "guide ee (ellipse)", "hold joint2"
  // When it actually began acting and let go, s; NaN until it has.
  double began() const { return began_; }
  double ended() const { return ended_; }

 protected:
  void Log(InteractionOutput& out, double time, const std::string& what) { out.events.push_back({time, Name() + " " + what}); }
  double began_ = std::numeric_limits<double>::quiet_NaN();
  double ended_ = std::numeric_limits<double>::quiet_NaN();
};

// A person's hand, live (xstiff view) or replayed (replay.cc): a force at a body point that
// comes and goes. Both log "hand takes hold" / "hand lets go" at the ticks where it changes;
// began() is the first hold, ended() the last let-go.
inline constexpr const char* kHandName = "hand";
class HandInteraction : public Interaction {
 protected:
  void NoteHold(InteractionOutput& out, double t);
  void NoteLetGo(InteractionOutput& out, double t);

 private:
  bool holding_ = false;
};

// A hold that a person ends (xstiff view): made with a long duration, LetGo(now) ends it so
// that the grip loosens over `ramp` from now. spec() is then a scripted hold (trigger time and
// duration) that acts the same at every tick, for the trial's replay.
class LiveHold : public Interaction {
 public:
  virtual void LetGo(double now) = 0;
  virtual bool gripping() const = 0;  // it has grabbed and not been let go
  virtual HoldSpec spec() const = 0;
};
std::unique_ptr<LiveHold> MakeLiveHold(const mjModel* m, const HoldSpec& spec);

// One interaction for a spec; site, body and joint names are resolved (InputError if unknown).
std::unique_ptr<Interaction> MakeInteraction(const mjModel* m, const InteractionSpec& spec);

// Smooth fade 0 → 1 over [t0, t0 + ramp] and 1 → 0 over [t1 − ramp, t1]: ½(1 − cos πs) ramps.
double Envelope(double t, double t0, double t1, double ramp);

// τ += Jᵀ·F for a force F (N, world) at a world point attached to body; jacp: scratch (3 x nv).
void AddPointForce(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& point,
                   const Eigen::Vector3d& force, std::vector<mjtNum>& jacp, Eigen::VectorXd& tau);

// x_body + R_body·p: a point p (body frame, m) in the world, computed the way MuJoCo places sites.
Eigen::Vector3d BodyPointInWorld(const mjData* d, int body, const double* point);

// false for a zero force: a hand that is not holding adds nothing (not even a +0)
bool HandForceActs(const Eigen::Vector3d& force);

// Velocity (m/s, world) of a world point attached to body, J_p·q̇.
Eigen::Vector3d PointVelocity(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& point,
                              std::vector<mjtNum>& jacp);

}  // namespace xstiff
