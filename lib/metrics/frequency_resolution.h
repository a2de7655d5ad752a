// Whether a recording resolves the frequencies its metrics report. Samples Δt apart resolve
// ω < ω_N = π/Δt (Nyquist); above it a mode aliases to a lower frequency and a sine fit of it
// can read 0.99999 at the wrong ω (Jaco's diag(50) mode, 7089 rad/s, fits 806 rad/s at 1 kHz).
// A fit also needs a few samples per period to place its frequency, so a frequency counts as
// resolved below ω_N / kResolutionMargin, at least 4 samples per period.
//
// Two things can tell that a frequency is not resolved: the model's stiffest mode ω_max
// (Eq. 3, linearised at the start) at or above that limit, which the motion may carry without
// any fitted ω showing it (aliasing folds it down), or a fitted ω at or above it. Either makes
// the frequency metrics (omega:*, fit:*, fit_min, freq_spread) not decidable: they are listed,
// a warning names the record rate that would resolve them, and an expectation on one of them
// neither passes nor fails (run/expectations.h).
#pragma once

#include <string>
#include <vector>

#include "metrics/run_metrics.h"

namespace xstiff {

constexpr double kResolutionMargin = 2;  // ω < ω_N / 2: ≥ 4 samples per period

struct FrequencyResolution {
  std::vector<std::string> undecidable;  // metric names, sorted
  std::string warning;                   // "" when every frequency is resolved
};

// `values`: a run's metrics (ComputeMetrics); `dt`: its sample interval (s); `omega_max`: the
// model's stiffest mode (rad/s; 0 when not known).
FrequencyResolution CheckFrequencyResolution(const MetricValues& values, double dt, double omega_max);

// The record rate (Hz) that resolves ω (rad/s) by the margin above, rounded up to 2 significant digits.
double RecordRateResolving(double omega);

// The names among `values` that are frequency metrics (omega:*, fit:*, fit_min, freq_spread).
std::vector<std::string> FrequencyMetricNames(const MetricValues& values);

}  // namespace xstiff
