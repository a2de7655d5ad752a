#include "common/mujoco_handlers.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <string>

#include "common/errors.h"

namespace xstiff {
namespace {

void ThrowMujocoError(const char* message) { throw RunError(std::string("MuJoCo error: ") + message); }
void PrintMujocoWarning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

}  // namespace

void InstallMujocoHandlers() {
  mju_user_error = ThrowMujocoError;
  mju_user_warning = PrintMujocoWarning;
}

}  // namespace xstiff
