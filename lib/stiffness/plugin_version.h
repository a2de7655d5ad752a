// The installed plugin's version check (<xstiff/stiffness.h>): xstiff reads mjModel and mjData
// through the struct layout of the MuJoCo headers it was built with, so it refuses to attach
// under any other run-time MuJoCo before it touches them. The run-time version is a parameter
// so that tests can fake a mismatch.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace xstiff {

// Throws MujocoVersionError unless runtime_version (as mj_version() gives it) == mjVERSION_HEADER.
void CheckMujocoVersion(int runtime_version);

// xstiff_attach with the run-time version given: 0 or an XSTIFF_ERROR_* code.
int AttachFromModelC(const mjModel* m, mjData* d, int runtime_version);

}  // namespace xstiff
