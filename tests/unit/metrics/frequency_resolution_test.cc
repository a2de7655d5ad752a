// metrics/frequency_resolution.h: a frequency the recording cannot resolve is not evidence.
#include "metrics/frequency_resolution.h"

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/single_frequency.h"

namespace xstiff {
namespace {

TEST(FrequencyResolution, AModeAboveTheLimitMakesEveryFrequencyMetricUndecidable) {
  const MetricValues values = {{"omega:a", 6.9}, {"fit:a", 0.999}, {"fit_min", 0.999}, {"freq_spread", 0.001},
                               {"energy_drift", 1e-6}};
  const double dt = 1e-3;  // 1 kHz: Nyquist 3142 rad/s, resolved below 1571 rad/s
  EXPECT_TRUE(CheckFrequencyResolution(values, dt, 1500).undecidable.empty());
  const FrequencyResolution r = CheckFrequencyResolution(values, dt, 7089);  // Jaco's stiffest diag(50) mode
  EXPECT_EQ(r.undecidable, (std::vector<std::string>{"fit:a", "fit_min", "freq_spread", "omega:a"}));
  EXPECT_NE(r.warning.find("7089 rad/s"), std::string::npos) << r.warning;
  EXPECT_NE(r.warning.find("record.rate >= 4600 Hz"), std::string::npos) << r.warning;  // 2·7089/π = 4513 → 4600
  // without the model's ω_max, a fitted ω at the limit still tells
  EXPECT_FALSE(CheckFrequencyResolution({{"omega:a", 1600}, {"fit_min", 1}}, dt, 0).undecidable.empty());
}

// The reason for the check: a sampled sine above Nyquist fits perfectly at its alias.
TEST(FrequencyResolution, AnAliasedSineFitsWellAtTheWrongFrequency) {
  const double dt = 1e-3, omega = 7089;
  Eigen::VectorXd x(2000);
  for (int i = 0; i < x.size(); ++i) x[i] = std::sin(omega * i * dt);
  const SinusoidFit fit = FitSingleSinusoid(x, dt);
  EXPECT_GT(fit.fit, 0.99);                        // a fit that looks right ...
  EXPECT_LT(fit.omega, M_PI / dt);                 // ... at a frequency below Nyquist: not ω
  EXPECT_NEAR(fit.omega, std::abs(omega - 2 * M_PI / dt), 1);  // the alias, |ω − 2π/Δt| = 806 rad/s
}

TEST(FrequencyResolution, TheRateThatResolvesIsRoundedUp) {
  EXPECT_DOUBLE_EQ(RecordRateResolving(1000), 640);  // 2·1000/π = 636.6
  EXPECT_GE(RecordRateResolving(7089) * M_PI / kResolutionMargin, 7089);
}

}  // namespace
}  // namespace xstiff
