# Fig. 2 with gravity on and Coriolis present: how far real dynamics are from Eq. (1).
# Gravity adds its own stiffness G = ∂g/∂q, not proportional to M, so K = λ·M(q0) splits into
# two frequencies (≈ 8.4 and 13.8 rad/s at λ = 50, `xstiff modes --gravity`). Going beyond the
# paper, gravity_aware sets K = λ·M(q0) − G(q0): K + G = λ·M(q0) restores one resonance at √λ
# for small amplitudes, but that K is indefinite (a controller, not a spring, can realise it).
description: >-
  Fig. 2 with gravity and Coriolis terms: K = λ·M(q0) vs the gravity-aware K = λ·M(q0) − G(q0)
  vs diagonal K, λ = 50, at the paper's initial velocity and at a tenth of it.
model: ../models/double_pendulum.xml
duration: 10.0
timestep: 0.001
integrator: RK4
gravity: true
cancel_bias: false
initial:
  q: [0, 0]
  qd: [3, -2]

variants:
  # K + G has modes at 8.44 and 13.8 rad/s (xstiff modes --gravity): spread ≈ 0.48 at any
  # amplitude. A single resonance would give < 0.05; 0.3 asserts the split is there.
  coupled_fixed:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    expect:
      freq_spread: {min: 0.3}
      energy_drift: {max: 1.0e-6}   # constant K + gravity is a potential: RK4 conserves it
  # At the paper's amplitude (≈ 0.4 rad) the nonlinear terms leave a spread of ≈ 0.11 even with
  # K + G = λ·M(q0): the single resonance is a small-amplitude property. No bound: a finding.
  gravity_aware:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed, gravity_aware: true, allow_indefinite: true}
    expect:
      energy_drift: {max: 1.0e-6}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
    expect:
      freq_spread: {min: 0.5}
  coupled_fixed_small:
    initial: {qd: [0.3, -0.2]}
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    expect:
      freq_spread: {min: 0.3}
  # Small amplitude: one resonance at √50 = 7.07 rad/s restored. Measured spread ≈ 3e-4 and
  # closure ≈ 1.4e-3, the residue of O(amplitude²) nonlinear terms; the bounds are ~10× that
  # and still 100× below the plain fixed K's values.
  gravity_aware_small:
    initial: {qd: [0.3, -0.2]}
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed, gravity_aware: true, allow_indefinite: true}
    expect:
      fit_min: {min: 0.999}
      freq_spread: {max: 0.005}
      orbit_closure: {max: 0.02}
  uncoupled_small:
    initial: {qd: [0.3, -0.2]}
    stiffness: {law: diagonal, k: 50}
    expect:
      freq_spread: {min: 0.5}

# Beyond the paper: the claim of §2 read for a pendulum under gravity.
report:
  readme:
    label: "Fig. 2, gravity"
    numbers: "gravity splits K = 50·M(q0) to {coupled_fixed_small.omega:joint1} / {coupled_fixed_small.omega:joint2} rad/s; K = λM − G restores one resonance at small amplitude (spread {gravity_aware_small.freq_spread|1}; beyond the paper)"
  # the paper-layout figure this file gets (docs/figures.md)
  figures:
    - {paper: [2], layout: phase_plots, file: fig02, variants: [coupled_fixed, gravity_aware, uncoupled, coupled_fixed_small, gravity_aware_small, uncoupled_small]}
  title: Free oscillation under gravity (beyond the paper)
  metrics: [omega:joint1, omega:joint2, freq_spread, fit_min, orbit_closure, energy_drift]
  claims:
    - text: With K = λ·M(q0) the pendulum has one dominant resonance, gravity included.
      checks:
        - {variant: coupled_fixed_small, metric: freq_spread, max: 0.05}
    - text: The gravity-aware K = λ·M(q0) − G(q0) restores one resonance at √λ for small amplitudes.
      checks:
        - {variant: gravity_aware_small, metric: freq_spread, max: 0.01}
        - {variant: gravity_aware_small, metric: orbit_closure, max: 0.05}
  note: >-
    Gravity's stiffness G = ∂g/∂q is not proportional to M, so K = λ·M(q0) alone splits into
    8.4 and 13.8 rad/s (`xstiff modes --gravity`): the paper's single resonance does not survive
    gravity. Subtracting G restores it in the small-amplitude limit, at the price of an
    indefinite K that only a controller can realise.
