#include "mujoco_warnings.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <map>
#include <mutex>
#include <utility>

#include "common/mujoco_handlers.h"

namespace xstiff::test {
namespace {

// MuJoCo calls the handler on whichever thread warns (a batch's workers, a pool's threads), so
// all of this is behind one mutex; it never calls MuJoCo or gtest while holding it.
struct WarningState {
  std::mutex mutex;
  std::map<int, std::pair<std::string, int>> allowed;  // id -> (text, warnings matched)
  int next_id = 1;
  std::vector<std::string> unexpected;
  void (*forward)(const char*) = nullptr;  // xstiff's handler, common/mujoco_handlers.cc
};

WarningState& State() {
  static WarningState* state = new WarningState;  // never destroyed: a thread may warn at exit
  return *state;
}

void CheckedWarning(const char* message) {
  WarningState& s = State();
  void (*forward)(const char*) = nullptr;
  {
    const std::lock_guard<std::mutex> lock(s.mutex);
    bool allowed = false;
    for (auto& [id, entry] : s.allowed) {
      if (std::string(message).find(entry.first) != std::string::npos) {
        ++entry.second;
        allowed = true;
      }
    }
    if (!allowed) s.unexpected.push_back(message);
    forward = s.forward;
  }
  if (forward) forward(message);
}

}  // namespace

ExpectMujocoWarning::ExpectMujocoWarning(std::string substring) : substring_(std::move(substring)) {
  WarningState& s = State();
  const std::lock_guard<std::mutex> lock(s.mutex);
  id_ = s.next_id++;
  s.allowed[id_] = {substring_, 0};
}

ExpectMujocoWarning::~ExpectMujocoWarning() {
  int count = 0;
  {
    WarningState& s = State();
    const std::lock_guard<std::mutex> lock(s.mutex);
    count = s.allowed[id_].second;
    s.allowed.erase(id_);
  }
  if (count == 0) ADD_FAILURE() << "expected a MuJoCo warning containing \"" << substring_ << "\"; none was raised";
}

int ExpectMujocoWarning::Count() const {
  WarningState& s = State();
  const std::lock_guard<std::mutex> lock(s.mutex);
  return s.allowed.at(id_).second;
}

void InstallMujocoWarningCheck() {
  // xstiff's handlers first (errors become RunError, warnings reach MujocoWarningCapture), as
  // the CLI installs them; the check goes in front of the warning handler and forwards to it
  InstallMujocoHandlers();
  WarningState& s = State();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (mju_user_warning == CheckedWarning) return;
  s.forward = mju_user_warning;
  mju_user_warning = CheckedWarning;
}

std::vector<std::string> TakeUnexpectedMujocoWarnings() {
  WarningState& s = State();
  const std::lock_guard<std::mutex> lock(s.mutex);
  return std::exchange(s.unexpected, {});
}

}  // namespace xstiff::test
