// MuJoCo's default handlers exit the process on an error and write MUJOCO_LOG.TXT into the
// working folder on a warning. xstiff installs its own, once per process: an error becomes a
// RunError exception (x86-64 C code carries unwind tables, so it propagates), a warning goes to
// stderr. Divergence itself is detected per run from mjData's warning counters, not from here.
#pragma once

namespace xstiff {

void InstallMujocoHandlers();

}  // namespace xstiff
