// The main() of both test binaries (xstiff_unit_tests, xstiff_e2e_tests): gtest, plus a
// listener that fails a test on any MuJoCo warning it did not announce with
// test::ExpectMujocoWarning (mujoco_warnings.h). A warning raised outside any test (a static
// suite set-up before the first test, a tear-down after the last) is charged to the next test
// to end, or fails the program if none does.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "mujoco_warnings.h"

namespace {

class MujocoWarningListener : public ::testing::EmptyTestEventListener {
  // gtest calls OnTestEnd of the listeners in reverse order, so this one runs before the
  // printer's: the failure shows under the test's name, and the test is reported FAILED
  void OnTestEnd(const ::testing::TestInfo&) override {
    for (const std::string& w : xstiff::test::TakeUnexpectedMujocoWarnings()) {
      ADD_FAILURE() << "MuJoCo warning: " << w
                    << "\n(a test that provokes it on purpose says so: test::ExpectMujocoWarning, "
                       "tests/support/mujoco_warnings.h)";
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  xstiff::test::InstallMujocoWarningCheck();
  ::testing::UnitTest::GetInstance()->listeners().Append(new MujocoWarningListener);
  int code = RUN_ALL_TESTS();
  // after the last test: a suite's tear-down, static destructors do not run yet
  const std::vector<std::string> late = xstiff::test::TakeUnexpectedMujocoWarnings();
  for (const std::string& w : late) std::fprintf(stderr, "MuJoCo warning after the last test: %s\n", w.c_str());
  if (!late.empty()) code = 1;
  return code;
}
