# Fair comparisons (issue 13) for Fig. 10-11: the optimal throw of the double pendulum
# (T = 1 s, |θ̇| ≤ 2 rad/s, from rest at q0 = [0, 0]) with K_c = 50·M(q0) against the
# uncoupled twins of K_c (law uncoupled_twin, docs/stiffness.md) instead of diag(50).
# Settings as fig10_11_double_pendulum_throw, 8 multistarts.
description: >-
  Fair comparisons for Fig. 10-11: optimal double-pendulum throw, T = 1 s, theta_dot_max = 2 rad/s,
  K = 50·M(q0) vs its four uncoupled twins.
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

variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
  twin_diagonal:
    stiffness: {law: uncoupled_twin, lambda: 50, match: diagonal}
  # The throw starts at rest at q_ref: no initial deflection or velocity to match. The
  # direction is a choice: [1, 0], the whole arm swung about the shoulder as one link, so
  # k = K_c(1,1) = 71.8.
  twin_energy:
    stiffness: {law: uncoupled_twin, lambda: 50, match: energy, direction: [1, 0]}
  twin_frobenius:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
  twin_lowest_frequency:
    stiffness: {law: uncoupled_twin, lambda: 50, match: lowest_frequency}
