// The xstiff stiffness plugin for any MuJoCo C++ program (docs/stiffness.md, "Use the plugin in
// your own program"). Attach a stiffness to an (mjModel, mjData) pair, then step with plain
// mj_step: xstiff's mjcb_passive adds τ = −K(q)·(q − q_ref) to qfrc_passive on the law's joints
// (and, if asked, cancels the Coriolis/centrifugal terms). Any mjcb_passive the program had
// installed before is kept and runs first. One attachment per (model, data); each data may step
// in its own thread. Attach and detach while that data is not stepping.
#pragma once

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace xstiff {

struct StiffnessSpec;  // a law and its parameters in C++: <xstiff/stiffness/stiffness_spec.h>

// The run-time MuJoCo (mj_version()) is not the one xstiff was built against.
class MujocoVersionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AttachOptions {
  bool cancel_bias = false;  // add C(q, q̇)·q̇ back: M q̈ + g(q) + K(q − q_ref) = 0 (Eq. 1 with gravity off)
};

// From the model's own MJCF <custom> xstiff_* fields (docs/stiffness.md). q_ref defaults to
// d->qpos at the time of the call; laws that look at the initial state use d->qvel.
// Returns the stiffness check's warnings (e.g. K not positive definite). Throws
// MujocoVersionError, or std::runtime_error (xstiff::InputError) naming the field that is
// missing or wrong, also when the model has no <custom> text xstiff_law.
std::vector<std::string> AttachStiffness(const mjModel* m, mjData* d, const AttachOptions& options = {});

// From a C++ spec; the same defaults and errors.
std::vector<std::string> AttachStiffness(const mjModel* m, mjData* d, const StiffnessSpec& spec,
                                         const AttachOptions& options = {});

// Removes the stiffness attached to (m, d), if any. Call it before mj_deleteData.
void DetachStiffness(const mjModel* m, const mjData* d);

const char* PluginVersion();     // the xstiff package version, e.g. "0.1.0"
int PluginMujocoVersion();       // mjVERSION_HEADER xstiff was built against, e.g. 222 for 2.2.2

}  // namespace xstiff
