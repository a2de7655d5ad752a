// The console's frames line for `run --render` on a terminal (batch/progress.h): frames done of
// all, the rate and the time left, as a pure function of the counts and the seconds; without a
// terminal the line is never printed (Progress::Frames does nothing unless live_frames).
#include <gtest/gtest.h>

#include "batch/progress.h"

namespace xstiff {
namespace {

TEST(Progress, TheFramesLineSaysFramesDoneRateAndTimeLeft) {
  EXPECT_EQ(FrameProgressText("fig03_04_push/coupled", 120, 241, 4.0),
            "frames fig03_04_push/coupled: 120/241, 30.0 frames/s, ~4 s left");
  EXPECT_EQ(FrameProgressText("fig03_04_push/compare", 10, 1000, 5.0),
            "frames fig03_04_push/compare: 10/1000, 2.0 frames/s, ~495 s left");
  // nothing drawn yet: no rate to tell, no time left to guess
  EXPECT_EQ(FrameProgressText("s/v", 0, 241, 0.0), "frames s/v: 0/241");
  EXPECT_EQ(FrameProgressText("s/v", 241, 241, 8.0), "frames s/v: 241/241, 30.1 frames/s, ~0 s left");
}

TEST(Progress, WithoutLiveFramesNothingIsTold) {
  Progress quiet(1, false, false);
  EXPECT_FALSE(quiet.live_frames());
  testing::internal::CaptureStderr();
  quiet.Frames("s/v", 1, 10);
  quiet.Frames("s/v", 10, 10);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace xstiff
