// The timestep advice (sim/timestep_advice.h) predicts the energy RK4 removes from the stiffest
// mode, steps·(ωh)⁶/72; the advice is given exactly when that loss or ω·h is too large (the
// prediction against a MuJoCo run of a model file: tests/e2e/timestep_advice_test.cc).
#include <gtest/gtest.h>

#include <cmath>

#include "run/run_kinds.h"
#include "sim/timestep_advice.h"
#include "stiffness/diagonal_law.h"
#include "test_support.h"

namespace xstiff {
namespace {

TEST(TimestepAdvice, GivenOnlyWhenTheStiffestModeIsUnderResolved) {
  // RK4, 3 s: at 0.1 ms the loss is 7e-8, no advice; at 1 ms 7e-3, advice with a timestep
  // that brings it to 1e-6
  EXPECT_EQ(TimestepAdvice(237, 1e-4, 3, Integrator::kRK4), "");
  const std::string advice = TimestepAdvice(237, 1e-3, 3, Integrator::kRK4);
  ASSERT_NE(advice, "");
  const size_t at = advice.find("a timestep of ");
  ASSERT_NE(at, std::string::npos) << advice;
  const double h_fine = std::stod(advice.substr(at + 14));
  // leading order: the advised h loses at most 1e-6, and not much less (the next term is −(ωh)²/8)
  EXPECT_LE(Rk4EnergyLoss(237, h_fine, 3 / h_fine), 1e-6);
  EXPECT_GE(Rk4EnergyLoss(237, h_fine, 3 / h_fine), 0.98e-6);
  // the double pendulum's diag(50) modes (5.6 and 36 rad/s) at 1 ms over 10 s: no advice
  EXPECT_EQ(TimestepAdvice(36, 1e-3, 10, Integrator::kRK4), "");
  // Euler: advice beyond ω·h = 1 only (its energy error oscillates, it does not accumulate)
  EXPECT_EQ(TimestepAdvice(237, 1e-3, 3, Integrator::kEuler), "");
  EXPECT_NE(TimestepAdvice(1500, 1e-3, 3, Integrator::kEuler).find("unstable beyond omega*h = 2"), std::string::npos);
  EXPECT_EQ(TimestepAdvice(0, 1e-3, 3, Integrator::kRK4), "");  // no spring
}

}  // namespace
}  // namespace xstiff
