// Does a trajectory close on itself after one period? And is energy conserved?
//
// Fig. 2 of the paper: started at q = [0, 0]ᵀ with q̇ = [3, −2]ᵀ, the coupled double
// pendulum (K = λ_s·M, Eq. (5)) traces a closed elliptical orbit in phase space, the
// uncoupled one (diagonal K) "exhibits multiple frequencies" and covers a large part of the
// phase space. With one common frequency ω_s = √λ_s every coordinate repeats after
// P = 2π/ω_s, so x(t + P) = x(t); with incommensurate modal frequencies it never does.
//
// RelativeDrift is the accompanying sanity check of the integrator: with a constant K the
// spring has a potential ½(q − q₀)ᵀK(q − q₀) and total energy must stay constant in the
// absence of damping and input, so a drift measures integration error, not physics.
//
// Pure functions over Eigen types; no MuJoCo, no I/O. See docs/metrics.md.

#ifndef XSTIFF_METRICS_ORBIT_CLOSURE_H_
#define XSTIFF_METRICS_ORBIT_CLOSURE_H_

#include <Eigen/Core>

namespace xstiff {

// Phase-space orbit closure of a sampled trajectory (dimensionless, ≥ 0):
//   closure = (1/M) Σ_{k=0}^{M−1} ‖x(t_k + P) − x(t_k)‖ / R,
//   R = √((1/N) Σ_k ‖x_k − x̄‖²)   (RMS distance of the samples from their mean),
// rows of `phase` are samples x_k = x(k·dt) (N), columns the phase coordinates (d), e.g.
// (q, q̇/ω_nominal) so that both halves carry the same units. P is the nominal period, s.
//
// The shift P/dt = j + f (j whole, 0 ≤ f < 1) is generally fractional; x(t_k + P) is
// interpolated by the cubic Lagrange polynomial through samples k+j−1 … k+j+2:
//   x(t_k + P) ≈ w₋₁·x_{k+j−1} + w₀·x_{k+j} + w₁·x_{k+j+1} + w₂·x_{k+j+2},
//   w₋₁ = −f(f−1)(f−2)/6,  w₀ = (f+1)(f−1)(f−2)/2,  w₁ = −(f+1)f(f−2)/2,  w₂ = (f+1)f(f−1)/6.
// Its error for a sinusoid of frequency ω is O((ω·dt)⁴): ≈ 1e-10 relative at ω = 7 rad/s,
// dt = 1 ms, where rounding the shift would leave O(ω·dt) ≈ 3e-3 and linear interpolation
// O((ω·dt)²) ≈ 5e-6 of artificial "non-closure". When f = 0 the samples are used as they
// are. The mean runs over every k for which all four samples exist (M = N − j − 2, or
// N − j when f = 0).
//
// 0 for a perfectly periodic orbit of period P; ≈ 2·sin(π·ε) for a harmonic orbit whose
// true period differs by the fraction ε (0.62 at ε = 0.1); O(1) for a quasi-periodic orbit.
//
// Edge cases: R = 0 (the trajectory is a single point, R ≤ 1e-12·max|x|) returns 0 — a
// point is trivially closed; never NaN. Throws std::invalid_argument for dt ≤ 0 or P < dt
// (non-finite either), fewer than kMinClosureSamples samples or too few to shift by P and
// average (M < kMinClosureSamples), no columns, or NaN/Inf samples; the message says how
// many samples a period needs.
double OrbitClosure(const Eigen::Ref<const Eigen::MatrixXd>& phase, double dt,
                    double period);

// Largest relative energy change over a series E_k (J, any consistent unit):
//   drift = max_k |E_k − E_0| / max(|E_0|, kTinyEnergy)   (dimensionless, ≥ 0).
// 0 for a constant series. kTinyEnergy keeps E_0 = 0 from dividing by zero; shift the
// energy zero (e.g. add the potential's offset) if E_0 may vanish, since the result then
// reads as an absolute drift in units of kTinyEnergy.
// Throws std::invalid_argument for an empty series or NaN/Inf entries (a diverged
// simulation should be reported as such, not as a number).
double RelativeDrift(const Eigen::Ref<const Eigen::VectorXd>& energy);

// Choosing the inputs.
//   - Phase coordinates: stack (q_i, q̇_i/ω) for every joint, ω the nominal frequency, so
//     that positions (rad) and scaled velocities (rad) weigh alike and a harmonic orbit at
//     ω is a circle in each (q_i, q̇_i/ω) plane. Unscaled q̇ lets the velocities dominate R
//     and the numerator whenever ω ≫ 1 rad/s.
//   - Period: P = 2π/ω_s with ω_s = √λ_s for the coupled system (Eq. (5)). Pass the same P
//     for the uncoupled system: the question is whether *that* orbit closes, and an orbit
//     with several incommensurate frequencies closes at no P.
//   - Offsets cancel: x(t + P) − x(t) and R do not depend on q₀, so q need not be
//     measured from the equilibrium.
//   - Integration error that shifts the simulated frequency by Δω makes the orbit miss by
//     the phase ω·P·(Δω/ω) each period: closure ≈ 2π·|Δω|/ω, slightly above 0 for a
//     coarse step even when the true system is exactly periodic.
//   - OrbitClosure needs more than one period of samples: floor(P/dt) + 4 with a fractional
//     shift, floor(P/dt) + 2 with a whole one. A caller's guard "P < duration" is not enough.

// Fewest samples OrbitClosure averages over (and accepts).
inline constexpr int kMinClosureSamples = 2;

// Floor of RelativeDrift's denominator, J.
inline constexpr double kTinyEnergy = 1e-12;

}  // namespace xstiff

#endif  // XSTIFF_METRICS_ORBIT_CLOSURE_H_
