// How a run ended is one value (record/run_result.h RunEnding), and every status is written
// from it: an aborted virtual-coupling run (a violated limit) has status `aborted` with its
// reason, not "ok" (variant_outcome.cc, the one status mapping), and each ending reads back.
#include <gtest/gtest.h>

#include "run/variant_outcome.h"

namespace xstiff {
namespace {

TEST(AbortedStatus, AnAbortedRunIsNeitherOkNorPassed) {
  VariantOutcome o;
  o.run.stop_time = 0.5;
  o.run.reason = "motion aborted (like libfranka's reflex): joint4 beyond its limit";
  EXPECT_STREQ(RunStatusText(o.run), "ok");
  EXPECT_FALSE(HasReason(o.run));

  o.run.ending = RunEnding::kAborted;
  EXPECT_STREQ(RunStatusText(o.run), "aborted");
  EXPECT_TRUE(HasReason(o.run));  // metrics.json and comparison.md then carry the reason
  EXPECT_FALSE(o.run.diverged());  // its motion up to the abort is complete: it has metrics
  EXPECT_FALSE(o.passed());
  EXPECT_EQ(StatusOf(o), RunStatus::kAborted);
  EXPECT_STREQ(RunStatusName(StatusOf(o)), "aborted");
  EXPECT_NE(StatusDetail(o).find("motion aborted"), std::string::npos);
}

TEST(AbortedStatus, EveryEndingHasOneNameThatReadsBack) {
  const std::pair<RunEnding, RunStatus> endings[] = {{RunEnding::kOk, RunStatus::kPassed},
                                                     {RunEnding::kDiverged, RunStatus::kDiverged},
                                                     {RunEnding::kSolverFailed, RunStatus::kSolverFailed},
                                                     {RunEnding::kAborted, RunStatus::kAborted}};
  for (const auto& [ending, status] : endings) {
    VariantOutcome o;
    o.run.ending = ending;
    EXPECT_EQ(RunEndingNamed(RunEndingName(ending)), ending) << RunEndingName(ending);
    EXPECT_EQ(StatusOf(o), status) << RunEndingName(ending);
    // no complete motion (timeseries.diverged.csv, no motion metrics) exactly for these two
    EXPECT_EQ(o.run.diverged(), ending == RunEnding::kDiverged || ending == RunEnding::kSolverFailed);
  }
  EXPECT_FALSE(RunEndingNamed("OK"));  // a status this version does not write: the run is not trusted
  EXPECT_FALSE(RunEndingNamed(""));
}

}  // namespace
}  // namespace xstiff
