// The test environment's MuJoCo warning check (tests/support/mujoco_warnings.h) with xstiff's
// own handlers (common/mujoco_handlers.h): an announced warning is allowed and counted, an
// unannounced one is kept for the test's end, and MujocoWarningCapture still collects.
#include "common/mujoco_handlers.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <thread>
#include <vector>

#include "mujoco_warnings.h"

namespace xstiff {
namespace {

TEST(MujocoWarningCheck, AnAnnouncedWarningIsAllowedAndCounted) {
  const test::ExpectMujocoWarning allow("xstiff test warning");
  mju_warning("an xstiff test warning, announced");
  mju_warning("another xstiff test warning");
  EXPECT_EQ(allow.Count(), 2);
  EXPECT_TRUE(test::TakeUnexpectedMujocoWarnings().empty());
}

TEST(MujocoWarningCheck, AnUnannouncedWarningOnAnyThreadIsKeptForTheTestsEnd) {
  std::thread([] { mju_warning("unannounced, on another thread"); }).join();
  const std::vector<std::string> kept = test::TakeUnexpectedMujocoWarnings();  // taken: the test passes
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], "unannounced, on another thread");
}

TEST(MujocoWarningCheck, TheLibrarysCaptureStillCollects) {
  const test::ExpectMujocoWarning allow("captured");
  MujocoWarningCapture capture;
  mju_warning("captured by the library");
  ASSERT_EQ(capture.Warnings().size(), 1u);
  EXPECT_EQ(capture.Warnings()[0], "captured by the library");
  EXPECT_EQ(allow.Count(), 1);
}

}  // namespace
}  // namespace xstiff
