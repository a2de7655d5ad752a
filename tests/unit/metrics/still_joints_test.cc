// Still joints are not fitted (run_metrics.cc): under K = λM a joint started at rest stays at
// rest, and fitting its round-off motion would blur the coupled-vs-uncoupled contrast (issue 13:
// coupled freq_spread 1.99 against 2.70 uncoupled on the iiwa with 2 of 7 joints moving).
#include <gtest/gtest.h>

#include <cmath>

#include "run/variant_outcome.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/scaled_inertia_law.h"
#include "test_support.h"

namespace xstiff {
namespace {

// the Menagerie iiwa 14 at its home keyframe, Eq. (1) exactly (no gravity, bias cancelled),
// initial velocity on joint2 and joint4 only
Scenario Iiwa() {
  Scenario s;
  s.name = "still";
  s.model = test::SourcePath("models/menagerie/iiwa14.xml");
  s.duration = 2;
  s.timestep = 0.0005;  // ω·h ≤ 0.12 for the highest diag(50) mode (237 rad/s, xstiff modes)
  s.gravity = false;
  s.cancel_bias = true;
  s.initial.q = {0, 0.785398, 0, -1.5708, 0, 0, 0};
  s.initial.qd = {0, 0.2, 0, -0.2, 0, 0, 0};
  s.record.site = "attachment_site";
  return s;
}

TEST(StillJoints, CoupledSpreadNearZeroWithStillJointsLeftOut) {
  Scenario s = Iiwa();
  s.stiffness.law = "scaled_inertia";
  ScaledInertiaParams p{50};
  p.mode = StiffnessMode::kConfiguration;  // K = 50·M(q): 50·M(q0) at the start
  s.stiffness.params = p;
  const VariantOutcome o = RunVariant(s);
  ASSERT_FALSE(o.run.diverged()) << o.run.reason;
  for (const char* j : {"joint1", "joint3", "joint5", "joint6", "joint7"}) {
    EXPECT_EQ(o.metrics.count("still:" + std::string(j)), 1u) << j;
    EXPECT_EQ(o.metrics.count("fit:" + std::string(j)), 0u) << j;
  }
  EXPECT_EQ(o.metrics.count("still:joint2"), 0u);
  EXPECT_NEAR(o.metrics.at("omega:joint2"), std::sqrt(50.0), 1e-6);
  EXPECT_LT(o.metrics.at("freq_spread"), 1e-6);  // one frequency, √50 (theory: 0)
  EXPECT_GT(o.metrics.at("fit_min"), 0.9999);
}

TEST(StillJoints, UncoupledSpreadStaysLarge) {
  Scenario s = Iiwa();
  s.stiffness.law = "diagonal";
  s.stiffness.params = DiagonalParams{{50}};
  const VariantOutcome o = RunVariant(s);
  ASSERT_FALSE(o.run.diverged()) << o.run.reason;
  // the inertial coupling moves the other joints at several frequencies: diag(50) modes 3.8-237 rad/s
  EXPECT_GT(o.metrics.at("freq_spread"), 0.5);
}

}  // namespace
}  // namespace xstiff
