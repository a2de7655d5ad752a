// An aborted virtual-coupling run (virtual_coupling_run.cc: a violated limit, `aborted` = 1) has
// status `aborted` with its reason, not "ok" (variant_outcome.cc, the one status mapping).
#include <gtest/gtest.h>

#include "run/variant_outcome.h"

namespace xstiff {
namespace {

TEST(AbortedStatus, AnAbortedRunIsNeitherOkNorPassed) {
  VariantOutcome o;
  o.run.stop_time = 0.5;
  o.run.reason = "motion aborted (like libfranka's reflex): joint4 beyond its limit";
  o.run.extra_metrics["aborted"] = 0;
  EXPECT_STREQ(RunStatusText(o.run), "ok");
  EXPECT_FALSE(HasReason(o.run));

  o.run.extra_metrics["aborted"] = 1;
  EXPECT_STREQ(RunStatusText(o.run), "aborted");
  EXPECT_TRUE(HasReason(o.run));  // metrics.json and comparison.md then carry the reason
  EXPECT_FALSE(o.passed());
  EXPECT_EQ(StatusOf(o), RunStatus::kAborted);
  EXPECT_STREQ(RunStatusName(StatusOf(o)), "aborted");
  EXPECT_NE(StatusDetail(o).find("motion aborted"), std::string::npos);

  // read back from metrics.json's status
  RunResult back;
  SetRunEnding("aborted", back);
  EXPECT_STREQ(RunStatusText(back), "aborted");
  EXPECT_FALSE(back.diverged);
}

}  // namespace
}  // namespace xstiff
