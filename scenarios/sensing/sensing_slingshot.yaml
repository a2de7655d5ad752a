# The slingshot (§3.1) under a real robot's sensing (issue 18): the draw along x of slingshot.yaml, with the virtual system fed a noisy,
# filtered external-torque estimate instead of the exact Jᵀf. franka_interface.md:
# tau_ext_hat_filtered is "filtered", its filter and noise are undocumented. Stated assumptions:
# white noise of σ N·m on every joint at the 1 kHz tick (seeded: virtual.seed), through a
# first-order low-pass at 10 Hz; σ swept from 0 to 1 N·m to find where each claim breaks.
# No expectations beyond the robot's limits: the sweep is meant to cross the breaking point.
description: >-
  Slingshot on the Panda (joints 1, 2, 4, λ = 10, drawn 5 cm back along x) with a noisy
  external-torque estimate: white noise σ = 0-1 N·m, 10 Hz first-order filter; coupled
  K = 10·M(q) vs diag(10).
model: ../../models/panda.xml
duration: 10.0
timestep: 0.001
integrator: Euler
initial:
  q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
joints: [joint1, joint2, joint4]
virtual: {tau_ext_filter: 10, tau_ext_noise: 0, seed: 1}
interactions:
  - guide: {site: ee, path: line, offset: [-0.05, 0, 0], start: 0.1, draw: 2.0, hold: 1.5, ramp: 0.05,
            stiffness: 300, damping: 30}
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
    label: "noisy torque estimate, slingshot"
    numbers: "retracing the displacement holds up to {upto 1}, the drawing direction up to {upto 2}"
  title: The slingshot, with a noisy torque estimate (noise tolerance)
  metrics: [release_angle_to_displacement, release_angle_to_draw, ee_straightness]
  claims:
    - text: Released, the coupled end effector moves back along the displacement it was drawn (within 5°), on a line.
      checks:
        - {variant: coupled, metric: release_angle_to_displacement, max: 5}
        - {variant: coupled, metric: ee_straightness, max: 0.01}
    - text: Released, it moves opposite to the drawing direction (within 5°).
      checks:
        - {variant: coupled, metric: release_angle_to_draw, max: 5}
