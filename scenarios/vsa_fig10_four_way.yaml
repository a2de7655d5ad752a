# Issue 30: can a coupled VSA throw faster than either fixed spring? Fig. 10's throw (double
# pendulum, T = 1 s, θ̇_max = 2 rad/s, hanging at rest) four ways, with equal bounds:
#   fixed coupled      K = 50·M(q0)
#   fixed uncoupled    K = k·I, the Frobenius twin of 50·M(q0) (‖K‖_F equal; docs/stiffness.md)
#   coupled VSA        K(t) = λ(t)·M(q0),  λ ∈ [25, 100] 1/s²
#   uncoupled VSA      K(t) = k(t)·I,      k ∈ [25, 100]·c, c = ‖M(q0)‖_F/√2 = 1.11696 kg·m²
# The Frobenius twin is linear in λ, so the one factor c maps λ's range, its start (50 → 55.848)
# and its rate (w_max) alike: at every instant ‖K_uncoupled‖_F equals ‖K_coupled‖_F of the same λ.
# A slow (w_max = 50 1/s³: the whole range in 1.5 s, longer than the throw) and a fast
# (w_max = 1000: the whole range in 75 ms) mechanism.
description: >-
  Issue 30: Fig. 10 throw, fixed coupled / fixed uncoupled (Frobenius twin) / coupled VSA /
  uncoupled VSA, lambda in [25, 100], slow and fast w_max.
model: ../models/double_pendulum.xml
timestep: 0.001
integrator: RK4
gravity: true
initial:
  q: [0, 0]
optimal_control:
  T: 1.0
  N: 100
  theta_dot_max: 2.0
  objective: speed
  hessian: exact
  guess: random
  seed: 1
  multistart: 8
expect:
  ipopt_status: {max: 1}
  constraint_violation: {max: 1.0e-6}
  # every design's replay follows its optimum to 1.7e-3 (measured) but the fast uncoupled VSA's
  # (3.6e-2 at N = 100: its switching stiffness is not resolved yet; docs/optimal_control.md)
  replay_speed_error: {max: 0.05}

variants:
  fixed_coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
  fixed_uncoupled:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
  vsa_coupled_slow:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    optimal_control: {vsa: {kind: coupled, min: 25, max: 100, w_max: 50}}
  vsa_coupled_fast:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    optimal_control: {vsa: {kind: coupled, min: 25, max: 100, w_max: 1000}}
  vsa_uncoupled_slow:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
    optimal_control: {vsa: {kind: uncoupled_common, min: 27.924, max: 111.696, w_max: 55.848}}
  vsa_uncoupled_fast:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
    optimal_control: {vsa: {kind: uncoupled_common, min: 27.924, max: 111.696, w_max: 1116.96}}
