// Every test fails on a MuJoCo warning it did not announce (tests/support/test_main.cc installs
// the check in both test binaries, docs/testing.md). A test that provokes a warning on purpose
// says which one, for the scope that provokes it:
//
//   const test::ExpectMujocoWarning allow("Nan, Inf or huge value in QACC");
//   ... the run that diverges ...
//
// A warning raised while an ExpectMujocoWarning lives and containing its text is allowed; the
// ExpectMujocoWarning itself fails the test if no such warning came (an expectation, so a test
// cannot keep an allowance it no longer needs). Any other warning, on any thread, fails the
// test that was running when it was raised.
//
// The check sits in front of xstiff's own handler (common/mujoco_handlers.h) and forwards every
// warning to it, so the library's MujocoWarningCapture still collects what it captures (model
// loading turns "XML contains a 'NaN'" into an InputError) and the rest is still printed.
#pragma once

#include <string>
#include <vector>

namespace xstiff::test {

class ExpectMujocoWarning {
 public:
  explicit ExpectMujocoWarning(std::string substring);
  ~ExpectMujocoWarning();
  ExpectMujocoWarning(const ExpectMujocoWarning&) = delete;
  ExpectMujocoWarning& operator=(const ExpectMujocoWarning&) = delete;

  // How many warnings containing the text were raised so far.
  int Count() const;

 private:
  std::string substring_;
  int id_ = 0;
};

// The check's side, for test_main.cc: installs the handler (once, after xstiff's own), and
// takes the warnings raised since the last call that no ExpectMujocoWarning allowed.
void InstallMujocoWarningCheck();
std::vector<std::string> TakeUnexpectedMujocoWarnings();

}  // namespace xstiff::test
