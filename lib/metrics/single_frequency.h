// Single-frequency content of a sampled signal.
//
// The paper's claim for the coupled system (§2, Eq. (5) K = λ_s·M(q), and Fig. 2) is that
// every joint oscillates at one common frequency ω_s = √λ_s: the phase plot of each joint
// is a closed ellipse. A closed ellipse in the (q_i, q̇_i) plane is exactly a signal that a
// single sinusoid explains completely, so the test of the claim is
//   - per joint: how much of the signal one sinusoid explains (fit → 1), and
//   - across joints: whether those sinusoids share a frequency (spread → 0).
// The uncoupled system (diagonal K) has n distinct modal frequencies ω_i = √λ_i from the
// generalised eigenproblem λ_i·M·ζ_i = K·ζ_i (Eq. (3)); a single sinusoid then explains
// only part of the variance and the fitted frequencies differ between joints.
//
// Pure functions over Eigen types; no MuJoCo, no I/O. See docs/metrics.md.

#ifndef XSTIFF_METRICS_SINGLE_FREQUENCY_H_
#define XSTIFF_METRICS_SINGLE_FREQUENCY_H_

#include <vector>

#include <Eigen/Core>

namespace xstiff {

// Result of FitSingleSinusoid.
struct SinusoidFit {
  double omega = 0;      // rad/s, best single frequency
  double amplitude = 0;  // of the fitted sinusoid, √(a² + b²), in the signal's units
  double fit = 0;        // fraction of the signal's variance explained, in [0, 1]
  double offset = 0;     // c, the fitted constant, in the signal's units
};

// Least-squares fit of x(t) ≈ c + a·sin(ωt) + b·cos(ωt) over ω, samples equally spaced by dt.
//
// Samples x_k = x(k·dt), k = 0 … N−1. For a fixed ω the model is linear in (c, a, b);
// eliminating c centres every column, so with x̃ = x − x̄, s̃ = sin(ωt) − mean, c̃ likewise,
//   [a b]ᵀ = G⁻¹·r,   G = [s̃·s̃  s̃·c̃; s̃·c̃  c̃·c̃],   r = [s̃·x̃; c̃·x̃],
//   SSR(ω) = SST − [a b]·r,   SST = x̃·x̃   (sum of squares about the mean),
//   fit(ω) = 1 − SSR/SST = [a b]·r / SST  ∈ [0, 1].
// ω is chosen to maximise fit(ω):
//   1. candidate from the peak of the periodogram |X_m|², m = 1 … N_fft/2, of x̃ zero-padded
//      to N_fft = the smallest power of two ≥ 4·N (bin spacing Δω = 2π/(N_fft·dt), a quarter
//      of the main lobe's half width 2π/(N·dt) or finer);
//   2. refined by Brent's method (parabolic steps guarded by golden-section steps) on
//      −fit(ω) in the bracket [ω_{m−1}, ω_{m+1}] of the peak bin's neighbours; should the
//      maximum land on an inner edge of the bracket (the periodogram peak is biased when
//      the record is shorter than about one cycle), the bracket is recentred on that edge
//      and the refinement repeated, uphill, at most 64 times.
// The exact sinusoid is recovered to Brent's tolerance (≈ √ε relative in ω), not to the
// bin spacing. Frequencies are limited to [0, π/dt] (Nyquist): no aliasing is undone.
//
// When several components have similar power the periodogram picks the strongest; for
// equal powers either may be returned (fit ≈ its share of the variance).
//
// Edge cases:
//   - a constant signal (SST ≤ N·(1e-12·max|x|)²) returns fit 0, omega 0, amplitude 0,
//     offset = mean: "no oscillation", never NaN;
//   - fewer than kMinSinusoidSamples samples, dt ≤ 0 or non-finite, or a non-finite sample
//     throw std::invalid_argument saying what was wrong.
//
// Cost: one FFT of size N_fft plus O(N) per Brent evaluation (≈ 40 evaluations).
SinusoidFit FitSingleSinusoid(const Eigen::Ref<const Eigen::VectorXd>& x, double dt);

// The fraction of variance explained by c + a·sin(ωt) + b·cos(ωt) at a given ω (rad/s),
// i.e. fit(ω) above, with amplitude and offset. Exposed so callers can score a signal at a
// known frequency (e.g. ω_s = √λ_s) instead of the best one. Same preconditions as
// FitSingleSinusoid, plus ω ≥ 0 finite. A constant signal returns fit 0.
SinusoidFit FitSinusoidAt(const Eigen::Ref<const Eigen::VectorXd>& x, double dt,
                          double omega);

// Relative spread of the fitted frequencies of several signals:
//   spread = (max_i ω_i − min_i ω_i) / mean_i ω_i   (dimensionless, ≥ 0).
// 0 when all signals share one frequency (the coupled system's single resonance).
// Every entry counts, including constant signals (ω = 0), which makes the spread large:
// filter those out first if they should not count. A single fit gives 0; if every ω is 0
// the spread is 0 (all equal). An empty list or a negative or non-finite ω throws
// std::invalid_argument.
double FrequencySpread(const std::vector<SinusoidFit>& fits);

// Reading the numbers.
//   - fit is the share of variance, not of amplitude: a 10 % second component (in
//     amplitude) costs only 1 % of fit. Two equal components give ≈ 0.5, three ≈ 1/3.
//   - Fit joint velocities q̇, not positions q, to test the single-resonance claim: a fast
//     mode with little displacement dominates the velocities (docs/metrics.md, pitfall).
//   - A decaying oscillation (damping) or a transient at the start lowers fit although the
//     frequency is single; pass the part of the record that should be steady.

// Fewest samples FitSingleSinusoid accepts: one more than the three model parameters, so
// that a perfect fit is not automatic.
inline constexpr int kMinSinusoidSamples = 4;

}  // namespace xstiff

#endif  // XSTIFF_METRICS_SINGLE_FREQUENCY_H_
