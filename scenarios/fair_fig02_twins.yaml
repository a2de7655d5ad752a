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
  # diag(71.8, 9.1): modes at 5.2 and 20.1 rad/s, but both joints' velocity is dominated by
  # the fast mode, so each fits one ≈ 17.3 rad/s and freq_spread (≈ 0.001) misses the slow
  # one; the fit (≈ 0.62) and the closure (≈ 1.6) show it. Bounds: far from one sinusoid
  # (fit 1) and from a closed orbit (0).
  twin_diagonal:
    stiffness: {law: uncoupled_twin, lambda: 50, match: diagonal}
    expect:
      fit_min: {max: 0.9}
      orbit_closure: {min: 0.3}
  # 31.8·I (d ∥ q̇(0) = [3, −2]): joints at ≈ 4.5 and 28 rad/s, spread ≈ 1.45
  twin_energy:
    stiffness: {law: uncoupled_twin, lambda: 50, match: energy}
    expect:
      freq_spread: {min: 0.5}
      orbit_closure: {min: 0.3}
  # 55.8·I: ≈ 6.0 and 38 rad/s, spread ≈ 1.46
  twin_frobenius:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
    expect:
      freq_spread: {min: 0.5}
      orbit_closure: {min: 0.3}
  # 79.0·I: the lowest mode is √50 = 7.07 rad/s by construction, and joint 1 moves mostly in
  # it (fitted 7.08); the other mode is ≈ 45 rad/s, spread ≈ 1.46
  twin_lowest_frequency:
    stiffness: {law: uncoupled_twin, lambda: 50, match: lowest_frequency}
    expect:
      omega:joint1: {min: 6.9, max: 7.3}
      freq_spread: {min: 0.5}
      orbit_closure: {min: 0.3}

# Fig. 2's two claims, each against each twin: the coupled K has one resonance (spread below
# 1 %, and at least 99 % of the energy in one frequency of Eq. 3: mode_energy_share, docs/metrics.md)
# and a closed orbit (closure below 1 %) where the twin has several (spread above 20 %, or more
# than 1 % of the energy outside its dominant mode) and an open one (closure above 20 %), the
# bounds of fig02_free_oscillation.
report:
  readme:
    label: "fair twins of Fig. 2 (`fair_fig02_twins.yaml`)"
    numbers: "Fig. 2's single resonance and closed orbit survive every uncoupled twin of K (twin diagonal: energy share {twin_diagonal.mode_energy_share}, closure {twin_diagonal.orbit_closure})"
  title: Fair comparisons for Fig. 2 — coupled K against its uncoupled twins
  variants: [coupled, coupled_fixed, uncoupled, twin_diagonal, twin_energy, twin_frobenius, twin_lowest_frequency]
  metrics: [omega:joint1, omega:joint2, freq_spread, fit_min, mode_energy_share, orbit_closure]
  claims:
    # freq_spread is blind here (both joints fit the fast mode: spread ≈ 0.001); the energy share is not
    - text: "Single resonance, against twin diagonal: the coupled K has one frequency, diag(K_c) several."
      checks:
        - {variant: coupled, metric: freq_spread, max: 0.01}
        - {variant: coupled, metric: mode_energy_share, min: 0.99}
        - {variant: twin_diagonal, metric: mode_energy_share, max: 0.99}
        - {variant: twin_diagonal, metric: fit_min, max: 0.99}
    - text: "Closed orbit, against twin diagonal: the coupled orbit closes, diag(K_c)'s does not."
      checks:
        - {variant: coupled, metric: orbit_closure, max: 0.01}
        - {variant: twin_diagonal, metric: orbit_closure, min: 0.2}
    - text: "Single resonance, against twin energy (equal ½dᵀKd at d ∥ q̇(0))."
      checks:
        - {variant: coupled, metric: freq_spread, max: 0.01}
        - {variant: coupled, metric: mode_energy_share, min: 0.99}
        - {variant: twin_energy, metric: freq_spread, min: 0.2}
        - {variant: twin_energy, metric: mode_energy_share, max: 0.99}
    - text: "Closed orbit, against twin energy."
      checks:
        - {variant: coupled, metric: orbit_closure, max: 0.01}
        - {variant: twin_energy, metric: orbit_closure, min: 0.2}
    - text: "Single resonance, against twin frobenius (equal ‖K‖_F)."
      checks:
        - {variant: coupled, metric: freq_spread, max: 0.01}
        - {variant: coupled, metric: mode_energy_share, min: 0.99}
        - {variant: twin_frobenius, metric: freq_spread, min: 0.2}
        - {variant: twin_frobenius, metric: mode_energy_share, max: 0.99}
    - text: "Closed orbit, against twin frobenius."
      checks:
        - {variant: coupled, metric: orbit_closure, max: 0.01}
        - {variant: twin_frobenius, metric: orbit_closure, min: 0.2}
    - text: "Single resonance, against twin lowest_frequency (the same lowest mode, √50)."
      checks:
        - {variant: coupled, metric: freq_spread, max: 0.01}
        - {variant: coupled, metric: mode_energy_share, min: 0.99}
        - {variant: twin_lowest_frequency, metric: freq_spread, min: 0.2}
        - {variant: twin_lowest_frequency, metric: mode_energy_share, max: 0.99}
    - text: "Closed orbit, against twin lowest_frequency."
      checks:
        - {variant: coupled, metric: orbit_closure, max: 0.01}
        - {variant: twin_lowest_frequency, metric: orbit_closure, min: 0.2}
  note: >-
    Every twin's orbit stays open (closure 1.1 to 1.6 over the coupled period 2π/√50), and the
    three k·I twins oscillate at two frequencies (spread ≈ 1.45), as diag(50) does. Against
    diag(K_c) freq_spread is blind: both joints fit ≈ 17.3 rad/s, the fast mode, which dominates
    their velocities, so the spread (≈ 0.001) misses the slow mode at 5.2 rad/s. The motion
    projected on the modes of Eq. (3) shows it: the dominant mode holds ≈ 85 % of the energy
    (mode_energy_share; 1 for the coupled K), and fit_min ≈ 0.62 says the motion is not one
    sinusoid. A limit of the spread metric, not a single resonance.
