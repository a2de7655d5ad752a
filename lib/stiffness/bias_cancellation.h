// cancel_bias: adds C(q, q̇) q̇ back into qfrc_passive so that MuJoCo integrates
// M q̈ + g(q) + K(q − q0) = 0 without Coriolis/centrifugal terms — with gravity off, exactly
// Eq. (1). MuJoCo computes qfrc_bias after mj_passive, so the callback evaluates its own RNE
// at the current stage's state.
#pragma once

#include <vector>

#include "stiffness/passive_dispatch.h"

namespace xstiff {

class BiasCancellation : public PassiveForce {
 public:
  explicit BiasCancellation(const mjModel* m);
  void Add(const mjModel* m, mjData* d) override;

 private:
  bool gravity_on_;
  std::vector<mjtNum> bias_, jac_;  // (nv), (3 x nv)
};

}  // namespace xstiff
