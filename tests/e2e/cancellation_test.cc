// The cancellation watchdog (common/cancellation.h): the backstop for code that cannot poll
// the flag, e.g. MuJoCo compiling a model when SIGTERM arrives.
#include "common/cancellation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>

#include "test_support.h"

namespace xstiff {
namespace {

TEST(Cancellation, TheWatchdogEndsAProcessThatDoesNotPollWithExitCode128PlusTheSignal) {
  const int code = test::RunInChild([] {
    RequestCancellation(SIGTERM);
    ArmCancellationWatchdog();
    // a loop that never polls: only the watchdog can end it before the 20 s are up
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < until) {
    }
    return 0;
  });
  EXPECT_EQ(code, 143);
}

}  // namespace
}  // namespace xstiff
