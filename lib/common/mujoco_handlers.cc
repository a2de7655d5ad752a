#include "common/mujoco_handlers.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <string>

#include "common/errors.h"

namespace xstiff {
namespace {

thread_local MujocoWarningCapture* t_capture = nullptr;

void ThrowMujocoError(const char* message) { throw RunError(std::string("MuJoCo error: ") + message); }
void PrintWarning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

}  // namespace

// MuJoCo calls the warning handler on the thread that raised the warning
void CaptureMujocoWarning(const char* message) {
  if (t_capture) {
    t_capture->warnings_.push_back(message);
  } else {
    PrintWarning(message);
  }
}

MujocoWarningCapture::MujocoWarningCapture() : outer_(t_capture) { t_capture = this; }
MujocoWarningCapture::~MujocoWarningCapture() { t_capture = outer_; }

void MujocoWarningCapture::Print() const {
  for (const std::string& w : warnings_) PrintWarning(w.c_str());
}

void InstallMujocoHandlers() {
  mju_user_error = ThrowMujocoError;
  mju_user_warning = CaptureMujocoWarning;
}

}  // namespace xstiff
