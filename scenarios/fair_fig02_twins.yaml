# Fair comparisons (issue 13) for Fig. 2: the free oscillation of the double pendulum from
# q = [0, 0] with q̇ = [3, −2] rad/s under Eq. (1) (no gravity, Coriolis cancelled), the
# coupled K against uncoupled twins of K_c = 50·M(q0) instead of diag(50) (law uncoupled_twin,
# docs/stiffness.md). K_c = [[71.8, 22.4], [22.4, 9.1]] N·m/rad: its distal spring is 9.1,
# not 50.
description: >-
  Fair comparisons for Fig. 2: free oscillation of the double pendulum from q = [0, 0],
  q̇ = [3, −2] rad/s under Eq. (1), coupled K = 50·M vs the four uncoupled twins of 50·M(q0).
model: ../models/double_pendulum.xml
duration: 10.0
timestep: 0.001
integrator: RK4
gravity: false
cancel_bias: true
initial:
  q: [0, 0]
  qd: [3, -2]
record:
  rate: 1000

variants:
  # as fig02_free_oscillation: K = λ·M(q), one resonance at √50 exactly
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
  # the constant K_c = 50·M(q0) the twins are made from
  coupled_fixed:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
  # the paper's comparison, for reference
  uncoupled:
    stiffness: {law: diagonal, k: 50}
  twin_diagonal:
    stiffness: {law: uncoupled_twin, lambda: 50, match: diagonal}
  twin_energy:
    stiffness: {law: uncoupled_twin, lambda: 50, match: energy}
  twin_frobenius:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
  twin_lowest_frequency:
    stiffness: {law: uncoupled_twin, lambda: 50, match: lowest_frequency}
