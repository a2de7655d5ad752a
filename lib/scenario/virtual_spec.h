// `virtual:` — the virtual system of Eq. (6)-(7) fed by the measured external torque. Its
// joints and K come from the scenario's `stiffness:` section (joints = the active joints,
// q_ref = q̂0); this holds what the measurement adds. Plain data, parsed by virtual_section.cc.
#pragma once

#include <cstdint>

namespace xstiff {

struct VirtualSpec {
  double tau_ext_filter = 0;  // Hz, first-order low-pass cut-off on τ_ext; 0 = unfiltered
  double tau_ext_noise = 0;   // N·m, standard deviation of white noise added per control tick
  uint64_t seed = 1;          // seeds the noise (a local generator: runs are reproducible)
  double free_from = -1;      // s, start of the free-motion window of the metrics; < 0 = end of the last interaction
};

}  // namespace xstiff
