# Figs. 3-4 under a real robot's sensing (issue 18): the push of fig03_04_push.yaml, with the
# virtual system fed a noisy, filtered external-torque estimate instead of the exact Jᵀf.
# franka_interface.md: tau_ext_hat_filtered is "filtered", filter and noise undocumented. Stated
# assumptions: white noise of σ N·m on every joint at the 1 kHz tick (seeded), through a
# first-order low-pass at 10 Hz; σ swept from 0 to 1 N·m to find where the claims break.
description: >-
  Push on the Panda (joints 1, 2, 4, λ = 10) with a noisy external-torque estimate: white noise
  σ = 0-1 N·m, 10 Hz first-order filter; coupled K = 10·M(q) vs diag(10).
model: ../../models/panda.xml
duration: 8.0
timestep: 0.001
integrator: Euler     # mj_step1/2 around the 1 kHz control tick (no RK4 there)
initial:
  q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
joints: [joint1, joint2, joint4]
virtual: {tau_ext_filter: 10, tau_ext_noise: 0, seed: 1}
interactions:
  - push: {site: ee, direction: [1, 0, 0], peak: 15, start: 0.1, duration: 0.2, profile: half_sine}
metrics:
  skip: 0.3
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration}
    expect: {limit_violations: {max: 0}}
  uncoupled:
    stiffness: {law: diagonal, k: 10}
    expect: {limit_violations: {max: 0}}
sweep:
  noise:
    values: [0, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
    set: virtual.tau_ext_noise

report:
  readme:
    label: "noisy torque estimate, push (`scenarios/sensing/`)"
    numbers: "the line holds up to {upto 1}, the closed orbits on joints 2, 4 up to {upto 2} and on joint 1 up to {upto 3} (σ in N·m of estimate noise; `docs/panda.md`)"
  figures: [3, 4]
  title: Pushing the Panda, with a noisy torque estimate (noise tolerance)
  metrics: [ee_straightness, closure:joint1, closure:joint2, closure:joint4, fit_min_active]
  claims:
    - text: After a push the coupled robot moves along a line.
      checks:
        - {variant: coupled, metric: ee_straightness, max: 0.01}
    - text: Its orbits close on joints 2 and 4, the joints the push moves.
      checks:
        - {variant: coupled, metric: closure:joint2, max: 0.01}
        - {variant: coupled, metric: closure:joint4, max: 0.01}
    - text: Its orbit closes on joint 1, which a push along x hardly moves.
      checks:
        - {variant: coupled, metric: closure:joint1, max: 0.01}
    - text: The uncoupled robot shows no such coordination (10x less straight).
      checks:
        - {variant: uncoupled, metric: ee_straightness, above: coupled, factor: 10}
