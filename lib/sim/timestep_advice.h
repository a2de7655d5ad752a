// Whether the timestep resolves the stiffest mode of a free run, and what to use if not
// (issue 13: thresholds that hold on the double pendulum fail on a 7-DoF arm whose diag(50)
// wrist modes sit at 230-280 rad/s, where 1 ms is coarse).
//
// For the harmonic mode ω, one RK4 step multiplies the amplitude by |R(iωh)| with
// R(z) = 1 + z + z²/2 + z³/6 + z⁴/24, so |R(iωh)|² = 1 − (ωh)⁶/72 + (ωh)⁸/576: the mode loses
// the fraction (ωh)⁶/72 of its energy per step and N·(ωh)⁶/72 over N steps, unnoticed unless an
// energy-drift bound catches it. RK4 is unstable beyond ωh = 2.83; MuJoCo's semi-implicit Euler
// beyond ωh = 2, and its implicit integrator damps the mode instead.
#pragma once

#include <string>

#include "scenario/scenario.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {

// ω_max of the linearised spring-mass system on the law's joints at q_ref, Eq. (3) (rad/s; 0
// without a spring or with no real mode).
double HighestModeFrequency(const BuiltStiffness& built);

// With a motor side (Eq. 9): the fastest rate of the 2n-DoF system, the highest ω of
// [M 0; 0 B] ẍ + [K −K; −K K] x = 0 and, with a velocity loop, its fastest pole, the largest
// eigenvalue of B⁻¹K_P (a real decay rate p, 1/s: RK4 is stable for p·h < 2.78, close to its
// 2.83 for ω·h, so the advice treats p as an ω). rad/s; 0 without a spring.
double HighestMotorModeFrequency(const BuiltStiffness& built, const MotorsSpec& motors);

// The energy fraction the mode ω loses to RK4 over `steps` steps of `h`: 1 − |R(iωh)|^(2·steps),
// ≈ steps·(ωh)⁶/72 while that is small.
double Rk4EnergyLoss(double omega, double h, double steps);

// "" when the timestep resolves ω_max; else one line for metrics.json `warnings` and the
// console: ω_max, ω·h, the predicted loss (RK4) or the stability limit (Euler), and the
// timestep at which RK4 would lose less than 1e-6 of that mode's energy over the run. Advice
// is given when RK4 loses more than 1e-4 over the run, or when ω·h > 1 (within a factor 2 of
// Euler's stability limit).
std::string TimestepAdvice(double omega_max, double h, double duration, Integrator integrator);

}  // namespace xstiff
