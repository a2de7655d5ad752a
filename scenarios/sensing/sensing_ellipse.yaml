# Figs. 5-6 under a real robot's sensing (issue 18): the ellipse guide of fig05_06_ellipse.yaml, with the virtual system fed a noisy,
# filtered external-torque estimate instead of the exact Jᵀf. franka_interface.md:
# tau_ext_hat_filtered is "filtered", its filter and noise are undocumented. Stated assumptions:
# white noise of σ N·m on every joint at the 1 kHz tick (seeded: virtual.seed), through a
# first-order low-pass at 10 Hz; σ swept from 0 to 1 N·m to find where each claim breaks.
# No expectations beyond the robot's limits: the sweep is meant to cross the breaking point.
description: >-
  Hand-guided ellipse on the Panda (joints 1, 2, 4, λ = 10) with a noisy external-torque
  estimate: white noise σ = 0-1 N·m, 10 Hz first-order filter; coupled K = 10·M(q) vs diag(10).
model: ../../models/panda.xml
duration: 14.0
timestep: 0.001
integrator: Euler
initial:
  q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
joints: [joint1, joint2, joint4]
virtual: {tau_ext_filter: 10, tau_ext_noise: 0, seed: 1}
interactions:
  - guide: {site: ee, path: ellipse, semi_axes: [0.06, 0.03], plane: xz, period: 1.987, cycles: 3,
            start: 0.1, stiffness: 300, damping: 30, ramp: 0.5}
metrics:
  skip: 6.1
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
    label: "noisy torque estimate, ellipse"
    numbers: "the periodic ellipse holds up to {upto 1} ({holds 1} noise levels)"
  figures: [5, 6]
  title: Hand-guiding the Panda along an ellipse, with a noisy torque estimate (noise tolerance)
  metrics: [ellipse_residual, ellipse_repeatability, ee_planarity, closure:joint2]
  claims:
    - text: Guided along an ellipse, the coupled robot keeps moving on a periodic, approximate ellipse.
      checks:
        - {variant: coupled, metric: ellipse_residual, max: 0.1}
        - {variant: coupled, metric: ellipse_repeatability, max: 0.01}
    - text: No such shape appears in the uncoupled robot (10x less repeatable).
      checks:
        - {variant: uncoupled, metric: ellipse_repeatability, above: coupled, factor: 10}
