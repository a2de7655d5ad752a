// Solving the throw of Eq. (13)-(14): initial guesses, Ipopt runs, multistart.
//
// Start s = 0 uses problem.initial_guess; starts s ≥ 1 are random with seed + s. The result
// is the successful start with the lowest objective (fastest throw); if none succeeded it is
// the lowest-objective failed start, with success() false; ties go to the lower start index.
// Every start's stats are kept.
//
// Each start is solved from its own guess in a fresh Ipopt application, so its solution does not
// depend on which starts were solved before it or in which process: the starts of one run can
// be spread over processes and machines (lib/batch, "starts as tasks") and picked afterwards
// with the same result, byte for byte (tested).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "ocp/throw_problem.h"
#include "ocp/throw_transcription.h"

namespace xstiff {

// One start's outcome: its stats and the point Ipopt returned (ThrowTranscription::Pack layout).
struct StartSolution {
  SolveStats stats;
  Eigen::VectorXd z;
};

// Where a solve's starts come from and go. `load(s)`: start s already solved (elsewhere, or by
// an earlier run of the same problem), or nothing; `save(s, solution)`: start s just solved.
// Either may be empty: every start is then solved, none kept.
struct StartStore {
  std::function<std::optional<StartSolution>(int start)> load;
  std::function<void(int start, const StartSolution& solution)> save;
};

// the whole solve (problem.model must be set); throws InputError for a bad problem
ThrowResult SolveThrow(const ThrowProblem& problem, const StartStore& store = {});

// start s (0 ≤ s < problem.multistart) alone, as SolveThrow solves it
StartSolution SolveThrowStart(const ThrowProblem& problem, int s);

// Whether a start kept in a file can be given to SolveThrow as solved: its point has the
// transcription's size, is finite and within the variable bounds (Ipopt's own relaxation of
// them, 1e-8 relative, allowed with margin), and its objective, speed and constraint
// violation are what the transcription computes at that point. A tampered or corrupt start
// (z scaled, objective −1e300) fails and is solved again.
bool StartMatchesProblem(const ThrowProblem& problem, const StartSolution& start);

// The result of a multistart from its starts' solutions, in start order (the rule above).
ThrowResult PickBestStart(const ThrowTranscription& transcription, std::vector<StartSolution> starts);

// one Ipopt run from z0 on a ready transcription; z_out is the point Ipopt returned
SolveStats SolveOnce(const ThrowProblem& problem, ThrowTranscription& transcription,
                     const Eigen::VectorXd& z0, Eigen::VectorXd& z_out);

// initial guesses on the collocation grid; at rest, torque-controlled motors hold g(q0)
Trajectory RestGuess(const ThrowTranscription& transcription, double T);
// u_i(t) = θ̇_max·clip(a_i sin(ω_i t + φ_i), ±1) with a_i ∈ [1, 3], ω_i ∈ [2, 12] rad/s,
// states integrated from x(0) by RK4: dynamically consistent, and in motion. With
// torque-controlled motors the same u is the motor speed a clipped velocity loop follows, τ the
// loop's torque, the states Eq. (8)-(9) under it (motor_guess.h: why not a random τ)
Trajectory RandomGuess(const ThrowProblem& problem, ThrowTranscription& transcription,
                       std::uint64_t seed);

}  // namespace xstiff
