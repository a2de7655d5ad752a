# Figs. 5-6 (paper §3.3): hand-guiding the flange along an ellipse in the x-z plane for three
# periods of the coupled resonance (2π/√10 = 1.987 s), then letting go. Claim: the coupled robot
# keeps tracing a periodic approximate ellipse ("entrained"); the uncoupled one does not.
description: >-
  Figs. 5-6 — the flange guided along an ellipse (x-z plane, 6 x 3 cm) for 3 cycles, then
  released; virtual coupling on joints 1, 2, 4: K = 10·M(q) vs diag(10).
model: ../models/panda.xml
duration: 14.0
timestep: 0.001
integrator: Euler
initial:
  q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
virtual: {}
interactions:
  - guide: {site: ee, path: ellipse, semi_axes: [0.06, 0.03], plane: xz, period: 1.987, cycles: 3,
            start: 0.1, stiffness: 300, damping: 30, ramp: 0.5}
metrics:
  skip: 6.1
variants:
  # one resonance: whatever state the hand leaves behind is a joint-space ellipse at √10, and the
  # flange traces its image. Measured: residual 0.052, repeatability 3e-6, planarity 1e-7.
  coupled:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration, joints: [joint1, joint2, joint4]}
    expect:
      ellipse_residual: {max: 0.1}        # an approximate ellipse: 5 % radial error is the arm's
                                          # kinematic curvature at a 10 x 7 cm orbit
      ellipse_repeatability: {max: 0.01}  # periodic: the same curve every 2π/√10
      ee_planarity: {max: 1.0e-4}         # in one plane
      closure:joint2: {max: 0.01}
      limit_violations: {max: 0}
  # diag(10): the entrained shape falls apart. Measured: residual 0.31, repeatability 1.49.
  uncoupled:
    stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}
    expect:
      ellipse_residual: {min: 0.2}        # 4x the coupled bound: not one ellipse
      ellipse_repeatability: {min: 0.5}   # not periodic at 2π/√10 (periodic gives ≈ 0)
      limit_violations: {max: 0}

# The paper's claims (judged by `xstiff report`, not gated).
report:
  readme:
    label: "Figs. 5-6, ellipse"
    numbers: "coupled ellipse residual {coupled.ellipse_residual|1}, repeatability {coupled.ellipse_repeatability|1}; uncoupled {uncoupled.ellipse_residual} / {uncoupled.ellipse_repeatability}"
  # the paper-layout figure this file gets (docs/figures.md)
  figures:
    - {paper: [5, 6], layout: joint_phases, file: fig05_06, parts: [fig05, fig06], variants: [coupled, uncoupled]}
  title: Hand-guiding the Panda along an ellipse
  metrics: [ellipse_residual, ellipse_repeatability, ee_planarity, closure:joint2, track_err_rel]
  claims:
    - text: Guided along an ellipse, the coupled robot keeps moving on a periodic, approximate ellipse.
      checks:
        - {variant: coupled, metric: ellipse_residual, max: 0.1}
        - {variant: coupled, metric: ellipse_repeatability, max: 0.01}
    - text: No such shape appears in the uncoupled robot.
      checks:
        - {variant: uncoupled, metric: ellipse_repeatability, above: coupled, factor: 10}
