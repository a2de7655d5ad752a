# Beyond the paper (issue 29): Fig. 2's double pendulum with real motors, Spong's model
# Eq. (8)-(9) with the motors free (τ = 0): 2n = 4 degrees of freedom, links and motors coupled
# only through the springs. Small amplitude (q̇(0) = [0.3, −0.2] rad/s), real dynamics (gravity
# off, Coriolis present and small), so the linearised modes predict the motion.
# Closed form (xstiff modes --motor-inertia): with K = λ·M(q0) and B = β·M(q0) the two non-zero
# modes both have ω² = λ(1 + 1/β) = 50·3 = 150, ω = 12.247 rad/s: the single resonance survives
# finite motor inertia, at a higher frequency. With a diagonal B, or a diagonal K, they split.
# θ̇(0) = −q̇(0)/β puts no momentum into the rigid mode q = θ (M q̇ + B θ̇ = 0 with B = βM), so
# the links oscillate about rest instead of drifting with the motors.
description: >-
  Fig. 2 with free motors (Eq. 8-9): K = 50·M(q0) with B = 0.5·M(q0), with a diagonal B, and
  K = diag(50, 50); small amplitude, no gravity.
model: ../models/double_pendulum.xml
duration: 20.0
timestep: 0.001
integrator: RK4
gravity: false
initial:
  q: [0, 0]
  qd: [0.3, -0.2]

variants:
  # one frequency, √150 = 12.247 rad/s; 1e-3 leaves room for the Coriolis terms at this
  # amplitude (the ideal-motor coupled_fixed of Fig. 2 spreads 0.11 at ten times the amplitude)
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: free, inertia: {beta: 0.5}, theta_rate: [-0.6, 0.4]}
    expect:
      freq_spread: {max: 1.0e-3}
      omega:joint1: {min: 12.2, max: 12.3}
      omega:joint2: {min: 12.2, max: 12.3}
      # links + springs + motors: a constant K is a potential and free motors do no work; RK4 at
      # 1 ms loses ~steps·(ωh)⁶/72 ≈ 1e-9 of the fastest mode
      energy_drift: {max: 1.0e-6}
  # the same K with a diagonal motor inertia, diag(0.5·M_ii(q0)) = diag(0.71773, 0.09107): the
  # modes split (xstiff modes … --motor-inertia 0.71773,0.09107 gives the prediction);
  # θ̇(0) = −B⁻¹ M(q0) q̇(0) again leaves the rigid mode at rest
  coupled_diagonal_b:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: free, inertia: [0.71773, 0.09107], theta_rate: [-0.475156, -1.075854]}
    expect:
      # measured 0.72 against 0.9999998 for coupled: each joint moves in two modes. Its dominant
      # frequencies happen to coincide (7.89 rad/s, freq_spread ≈ 5e-4), so freq_spread alone
      # cannot tell this case apart: fit_min does. 0.95 is the Fig. 2 bound for "several".
      fit_min: {max: 0.95}
      energy_drift: {max: 1.0e-6}
  # the series-elastic design with the same motors: several frequencies, as with ideal motors
  uncoupled:
    stiffness: {law: diagonal, k: 50}
    motors: {control: free, inertia: {beta: 0.5}, theta_rate: [-0.6, 0.4]}
    expect:
      freq_spread: {min: 0.5}
      energy_drift: {max: 1.0e-6}

report:
  readme:
    label: "Real motors: Fig. 2 with free motors"
    numbers: "K = 50·M(q0), B = 0.5·M(q0): one frequency {coupled.omega:joint1|5} rad/s (closed form √150 = 12.247, spread {coupled.freq_spread}); diagonal B: fit {coupled_diagonal_b.fit_min|2}; uncoupled spread {uncoupled.freq_spread|2}"
  title: "Beyond the paper: real motors — free oscillation with motor inertia"
  summary: >-
    With free motors of inertia B = 0.5·M(q0) the coupled links swing at one frequency,
    {coupled.omega:joint1|5} and {coupled.omega:joint2|5} rad/s against the predicted
    {coupled.motor_mode_omega_low|5} (√(λ(1 + 1/β)) = √150; spread {coupled.freq_spread|2}, fit
    {coupled.fit_min|6}): the single resonance survives finite motor inertia, raised by the
    factor √(1 + 1/β). A diagonal B of the same diagonal splits it (predicted
    {coupled_diagonal_b.motor_mode_omega_low|3} and {coupled_diagonal_b.motor_mode_omega_high|3} rad/s,
    fit {coupled_diagonal_b.fit_min|2}); the series-elastic design stays multi-frequency
    (spread {uncoupled.freq_spread|2}). Links, springs and motors together conserve energy to
    {coupled.energy_drift|2} (coupled) and {uncoupled.energy_drift|2} (uncoupled).
  metrics: [motor_mode_omega_low, motor_mode_omega_high, motor_mode_spread, fit_min, freq_spread, omega:joint1, omega:joint2, energy_drift]
  note: >-
    freq_spread compares each joint's dominant frequency only: with a diagonal B both joints are
    dominated by the same one of the two modes (spread ≈ 5e-4), so the split shows in fit_min.
  claims:
    - text: With K = λ·M(q0) and motors of inertia B = β·M(q0), the free links still oscillate at one frequency, ω² = λ(1 + 1/β).
      checks:
        - {variant: coupled, metric: freq_spread, max: 1.0e-3}
        - {variant: coupled, metric: omega:joint1, min: 12.2, max: 12.3}
    - text: A motor inertia not shaped like M(q0) splits the coupled design's resonance.
      checks:
        - {variant: coupled_diagonal_b, metric: fit_min, max: 0.95}
    - text: The series-elastic design stays multi-frequency with real motors.
      checks:
        - {variant: uncoupled, metric: freq_spread, min: 0.5}
