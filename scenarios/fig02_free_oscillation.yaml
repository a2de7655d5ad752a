# Fig. 2: the elastic double pendulum released from the equilibrium q = [0, 0] with
# q̇ = [3, −2] rad/s, under Eq. (1) exactly: no gravity, Coriolis/centrifugal terms cancelled.
# Claim: with K = λ·M(q) the phase plot is a closed ellipse (one resonance, ω = √λ); with a
# diagonal K the motion has several frequencies and fills the phase space.
# λ is not given for Fig. 2: 50 is the paper's optimal-control value.
description: >-
  Fig. 2 — free oscillation of the double pendulum from q = [0, 0], q̇ = [3, −2] rad/s under
  Eq. (1) (no gravity, Coriolis cancelled), λ = 50: coupled K = λ·M(q) vs diagonal K = diag(λ).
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
  # Eq. (1) with K = λ·M(q): q̈ = −λ(q − q0) exactly, so theory gives fit 1, spread 0 and
  # closure 0; the bounds leave room only for RK4's ~1e-10 error and the fit's refinement.
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
    expect:
      fit_min: {min: 0.9999}
      freq_spread: {max: 0.001}
      orbit_closure: {max: 1.0e-4}
  # diag(50) has modes at 5.63 and 36.1 rad/s (xstiff modes): spread ≈ 1.46. One common
  # resonance would give ≈ 0, so 0.5 separates the two behaviours with a wide margin; a
  # closed orbit would give closure ≈ 0, 0.3 is far from it.
  uncoupled:
    stiffness: {law: diagonal, k: 50}
    expect:
      freq_spread: {min: 0.5}
      orbit_closure: {min: 0.3}
      fit_min: {max: 0.95}
  # Real dynamics, constant K = λ·M(q0) (Eq. 10), Coriolis present: the joints drift apart to
  # ≈ 7.1 and 7.9 rad/s (spread ≈ 0.11). Still far closer to one resonance than the diagonal
  # twin below (≈ 1.46): 0.25 is the bound between "nearly one" and "several".
  coupled_fixed:
    cancel_bias: false
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    expect:
      freq_spread: {max: 0.25}
      energy_drift: {max: 1.0e-6}   # constant K is a potential: RK4 at 1 ms conserves energy (~1e-11)
  uncoupled_coriolis:
    cancel_bias: false
    stiffness: {law: diagonal, k: 50}
    expect:
      freq_spread: {min: 0.5}
      energy_drift: {max: 1.0e-6}
  # λ = 10, the paper's hardware value: amplitudes near 1 rad make the Coriolis terms visible
  coupled_lambda10:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration}
    expect:
      fit_min: {min: 0.9999}
      freq_spread: {max: 0.001}
      orbit_closure: {max: 1.0e-4}
  uncoupled_lambda10:
    stiffness: {law: diagonal, k: 10}
    expect:
      freq_spread: {min: 0.5}
  # A finding, not the paper's claim: at amplitudes near 1 rad the Coriolis terms split the
  # fixed-K resonance (≈ 3.17 vs 4.94 rad/s, spread ≈ 0.44). The bound asserts the split is
  # real (a single resonance would give < 0.05) so a change that hides it is noticed.
  coupled_fixed_lambda10:
    cancel_bias: false
    stiffness: {law: scaled_inertia, lambda: 10, mode: fixed}
    expect:
      freq_spread: {min: 0.2}
      energy_drift: {max: 1.0e-6}
  uncoupled_coriolis_lambda10:
    cancel_bias: false
    stiffness: {law: diagonal, k: 10}
    expect:
      freq_spread: {min: 0.5}

# The paper's claims, judged in the report (not gated). "One resonance" is read as a frequency
# spread below 1 %, a fit above 0.99, at least 99 % of the energy in one frequency of Eq. (3)
# (mode_energy_share, docs/metrics.md) and a closure below 1 % of the orbit size — what a phase
# plot shows as one closed ellipse; "multiple frequencies" as a spread above 20 %.
report:
  readme:
    label: "Fig. 2, Eq. (1) and Coriolis"
    numbers: "K = 50·M(q): one resonance, spread {coupled.freq_spread|1}, closure {coupled.orbit_closure|1}; diag(50): {uncoupled.omega:joint1} and {uncoupled.omega:joint2} rad/s; with Coriolis, K = 50·M(q0) spread {coupled_fixed.freq_spread} (10·M(q0): {coupled_fixed_lambda10.freq_spread})"
  # the paper-layout figure this file gets (docs/figures.md)
  figures:
    - {paper: [2], layout: phase_plots, file: fig02, variants: [coupled, uncoupled]}
  title: Free oscillation of the elastic double pendulum
  variants: [coupled, uncoupled, coupled_fixed, uncoupled_coriolis, coupled_lambda10, uncoupled_lambda10, coupled_fixed_lambda10]
  metrics: [omega:joint1, omega:joint2, freq_spread, fit_min, mode_energy_share, orbit_closure, directedness_q, energy_drift]
  claims:
    - text: With K = λ·M(q) the system moves on a closed elliptical orbit with a single resonance.
      checks:
        - {variant: coupled, metric: freq_spread, max: 0.01}
        - {variant: coupled, metric: orbit_closure, max: 0.01}
        - {variant: coupled, metric: fit_min, min: 0.99}
        - {variant: coupled, metric: mode_energy_share, min: 0.99}
    - text: With a diagonal K the system oscillates at several frequencies and covers phase space.
      checks:
        - {variant: uncoupled, metric: freq_spread, min: 0.2}
        - {variant: uncoupled, metric: orbit_closure, min: 0.2}
  note: >-
    Under Eq. (1) exactly the claim holds to machine precision. With the Coriolis terms a real
    robot has, the constant K = λ·M(q0) is still far closer to one resonance than diag(λ) at
    λ = 50 (spread ≈ 0.11 vs 1.46), but at λ = 10, where the amplitude nears 1 rad, Coriolis
    splits it (≈ 0.44). Position-only measures (directedness_q) flatter the uncoupled system:
    its fast mode carries little displacement; the velocity fits show it.
