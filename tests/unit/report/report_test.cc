// Claims and their verdicts (report/claims.h); the reproduction report a batch is read into:
// tests/e2e/report_test.cc.
#include <gtest/gtest.h>

#include "report/claims.h"
#include "test_support.h"

namespace xstiff {
namespace {

TEST(Claims, ChecksAbsoluteBoundsAndComparisonsBetweenVariants) {
  const MetricsByVariant metrics = {{"coupled", {{"spread", 0.001}, {"speed", 8.0}}},
                                    {"uncoupled", {{"spread", 1.4}, {"speed", 9.0}}}};
  Claim one_resonance{"coupled has one resonance", {{"coupled", "spread", std::nullopt, 0.01, "", "", 1}}};
  EXPECT_TRUE(EvaluateClaim(one_resonance, metrics).holds);
  Claim faster{"coupled throws faster", {{"coupled", "speed", std::nullopt, std::nullopt, "", "uncoupled", 1}}};
  const ClaimResult r = EvaluateClaim(faster, metrics);
  EXPECT_FALSE(r.holds);
  EXPECT_TRUE(r.known);
  ASSERT_EQ(r.evidence.size(), 1u);
  EXPECT_NE(r.evidence[0].find("fails"), std::string::npos) << r.evidence[0];
  Claim tenth{"coupled spread below a tenth of uncoupled", {{"coupled", "spread", std::nullopt, std::nullopt, "uncoupled", "", 0.1}}};
  EXPECT_TRUE(EvaluateClaim(tenth, metrics).holds);
  Claim missing{"needs a metric nobody has", {{"coupled", "wobble", 0.0, std::nullopt, "", "", 1}}};
  EXPECT_FALSE(EvaluateClaim(missing, metrics).known);

  EXPECT_EQ(OverallVerdict({EvaluateClaim(one_resonance, metrics)}), Verdict::kReproduced);
  EXPECT_EQ(OverallVerdict({EvaluateClaim(one_resonance, metrics), EvaluateClaim(faster, metrics)}), Verdict::kPartly);
  EXPECT_EQ(OverallVerdict({EvaluateClaim(faster, metrics)}), Verdict::kNotReproduced);
  EXPECT_EQ(OverallVerdict({EvaluateClaim(missing, metrics)}), Verdict::kUnknown);
  EXPECT_EQ(OverallVerdict({}), Verdict::kUnknown);
}

// A value fixed by the model's structure is not evidence: a claim that reads one is "not
// applicable", counted neither for nor against the verdict (issue 25, 6: e_cross into the
// shoulder's rotation is 0 because M(q0) decouples that joint, and read as confirmation).
TEST(Claims, AMetricZeroByConstructionMakesTheClaimNotApplicable) {
  const MetricsByVariant metrics = {{"coupled", {{"e_cross:rot", 0.0}, {"speed", 8.0}}}, {"uncoupled", {{"speed", 9.0}}}};
  const NotApplicableByVariant zero = {{"coupled", {{"e_cross:rot", "zero by construction: K has no coupling into rot"}}}};
  Claim no_flow{"no energy flows back", {{"coupled", "e_cross:rot", std::nullopt, 1e-9, "", "", 1}}};
  EXPECT_TRUE(EvaluateClaim(no_flow, metrics).holds);  // without knowing the structure it would confirm
  const ClaimResult r = EvaluateClaim(no_flow, metrics, zero);
  EXPECT_FALSE(r.holds);
  EXPECT_FALSE(r.applicable);
  ASSERT_EQ(r.evidence.size(), 1u);
  EXPECT_NE(r.evidence[0].find("not applicable, zero by construction"), std::string::npos) << r.evidence[0];
  Claim faster{"coupled throws faster", {{"coupled", "speed", std::nullopt, std::nullopt, "", "uncoupled", 1}}};
  EXPECT_EQ(OverallVerdict({r, EvaluateClaim(faster, metrics, zero)}), Verdict::kNotReproduced);
  EXPECT_EQ(OverallVerdict({r}), Verdict::kUnknown);  // nothing judged
}

}  // namespace
}  // namespace xstiff
