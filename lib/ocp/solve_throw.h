// Solving the throw of Eq. (13)-(14): initial guesses, Ipopt runs, multistart.
//
// Start s = 0 uses problem.initial_guess; starts s ≥ 1 are random with seed + s. The result
// is the successful start with the lowest objective (fastest throw); if none succeeded it is
// the lowest-objective failed start, with success() false. Every start's stats are kept.
#pragma once

#include <cstdint>

#include "ocp/throw_problem.h"
#include "ocp/throw_transcription.h"

namespace xstiff {

// the whole solve (problem.model must be set); throws InputError for a bad problem
ThrowResult SolveThrow(const ThrowProblem& problem);

// one Ipopt run from z0 on a ready transcription; z_out is the point Ipopt returned
SolveStats SolveOnce(const ThrowProblem& problem, ThrowTranscription& transcription,
                     const Eigen::VectorXd& z0, Eigen::VectorXd& z_out);

// initial guesses on the collocation grid
Trajectory RestGuess(const ThrowTranscription& transcription, double T);
// u_i(t) = θ̇_max·clip(a_i sin(ω_i t + φ_i), ±1) with a_i ∈ [1, 3], ω_i ∈ [2, 12] rad/s,
// states integrated from x(0) by RK4: dynamically consistent, and in motion
Trajectory RandomGuess(const ThrowProblem& problem, ThrowTranscription& transcription,
                       std::uint64_t seed);

}  // namespace xstiff
