// The columns every run records first, and their values at the current state: time, q:<joint>…,
// qd:<joint>…, ee:x|y|z, E:kin, E:spring, E:gravity, E:total. The free run, the optimal-control
// replay and the virtual-coupling run all fill their rows here, then append their own columns.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "model/model.h"

namespace xstiff {

struct RunEnergies {
  double kinetic = 0;   // ½ q̇ᵀ M q̇, J
  double spring = 0;    // ½ δᵀ K(q) δ, J (a potential only for constant K)
  double gravity = 0;   // MuJoCo's potential energy −Σ m_b g·x_b, J
  double motor = 0;     // ½ θ̇ᵀ B θ̇, J: the motors' kinetic energy (Eq. 9; 0 for ideal motors)
  double total() const { return kinetic + spring + gravity + motor; }
};

// Kinetic and gravity energy from d's current M(q) and body positions (computed here rather
// than by mj_energyPos/Vel, which MuJoCo 2.2.2 leaves at zero unless the energy flag makes every
// step pay for them); `spring` is the stiffness law's own energy.
RunEnergies ComputeRunEnergies(const mjModel* m, const mjData* d, double spring);

std::vector<std::string> RecordingColumns(const std::vector<ScalarJoint>& joints);

// Writes the RecordingColumns values of the current state into row[0 …]; returns the number
// written (the first column of the run kind's own).
// `point`: record.site's site or body (model.h RequireSiteOrBody); `site`: a site id.
size_t FillRecordingRow(const mjData* d, const std::vector<ScalarJoint>& joints, RecordPoint point, const RunEnergies& e,
                        double* row);
size_t FillRecordingRow(const mjData* d, const std::vector<ScalarJoint>& joints, int site, const RunEnergies& e,
                        double* row);

}  // namespace xstiff
