# Figs. 3-4 (paper §3.2): the Panda behind its joint-velocity interface runs the virtual system
# of Eq. (6)-(7) on joints 1, 2 and 4 (λ_s = 10, or diag(10) uncoupled: footnote 1). Starting at
# rest at q_ready, a 15 N half-sine push of 0.2 s along world x at the flange; then free motion.
# Claim: the coupled robot moves along a line with closed orbits on every joint; the uncoupled
# one shows no such coordination. The line runs along J_a M_a⁻¹ J_aᵀ f, not along f itself
# (measured.md): ee_align_mobility checks that, ee_align_push reports the angle to the push.
description: >-
  Figs. 3-4 — push along x at the flange of the Panda, virtual coupling on joints 1, 2, 4:
  coupled K = 10·M(q) vs diagonal K = diag(10).
model: ../models/panda.xml
duration: 8.0
timestep: 0.001
integrator: Euler     # mj_step1/2 around the 1 kHz control tick (no RK4 there)
initial:
  q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
virtual: {}
interactions:
  - push: {site: ee, direction: [1, 0, 0], peak: 15, start: 0.1, duration: 0.2, profile: half_sine}
metrics:
  skip: 0.3           # the core metrics describe the free motion after the push
variants:
  # K = 10·M(q) (Eq. 6 with the law's configuration mode): q̂̈ = −λ(q̂ − q̂0) + M⁻¹τ_ext, so
  # after the push every active joint is harmonic at √10 on the line M⁻¹Jᵀf in joint space.
  # Measured (docs/panda.md): straightness 0.0020, align_mobility 0.9999, align_push 0.93,
  # closure ≈ 3e-5, spread ≈ 7e-6, tracking error 0.5 % of the command.
  coupled:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration, joints: [joint1, joint2, joint4]}
    expect:
      ee_straightness: {max: 0.01}       # a line; the 0.002 left is the arm's curvature at ±5 cm
      ee_align_mobility: {min: 0.99}     # the line runs along J_a M_a⁻¹ J_aᵀ f (measured.md)
      ee_align_push: {min: 0.85}         # that direction is 21° from x at q_ready (|cos| 0.935)
      fit_min_active: {min: 0.99}        # one sinusoid per active joint ("closed orbits")
      freq_spread_active: {max: 0.01}    # ... at one common frequency
      closure:joint1: {max: 0.01}        # the orbit closes after 2π/√10 (1 % slack for tracking)
      closure:joint2: {max: 0.01}
      closure:joint4: {max: 0.01}
      track_err_rel: {max: 0.05}         # the robot follows q̇_des within 5 % (measured 0.5 %)
      limit_violations: {max: 0}         # a 15 N push stays far inside the Panda's limits
  # diag(10) with the Panda's M: three modes, none at √10. Measured: straightness 0.23,
  # align_mobility 0.23, closure 1.7-1.9, fit_min_active 0.73.
  uncoupled:
    stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}
    expect:
      ee_straightness: {min: 0.05}       # no line: 20x the coupled bound's margin side
      closure:joint2: {min: 0.5}         # no common period (a closed orbit gives ≈ 0)
      fit_min_active: {max: 0.95}        # several frequencies in a joint's velocity
      limit_violations: {max: 0}

# The paper's claims (judged by `xstiff report`, not gated). "A line" is read as a second-to-first
# principal variance below 0.01 (a 10:1 aspect ratio of the path) and "closed orbits" as closure
# below 1 % of the orbit size.
report:
  readme:
    label: "Figs. 3-4, push"
    numbers: "coupled path straightness {coupled.ee_straightness|1} vs {uncoupled.ee_straightness}, closed orbits on joints 1, 2, 4 (closure ≤ {coupled.closure:joint2|1}); the line runs along J M⁻¹ Jᵀ f (alignment {coupled.ee_align_mobility|3}), not the push ({coupled.ee_align_push})"
  # the paper-layout figure this file gets (docs/figures.md)
  figures:
    - {paper: [3, 4], layout: joint_phases, file: fig03_04, parts: [fig03, fig04], variants: [coupled, uncoupled]}
  title: Pushing the Panda along a straight line
  metrics: [ee_straightness, ee_align_mobility, ee_align_push, fit_min_active, freq_spread_active, closure:joint1, closure:joint2, closure:joint4, track_err_rel]
  claims:
    - text: After a push along x the coupled robot moves back and forth along a line, with closed orbits on all three joints.
      checks:
        - {variant: coupled, metric: ee_straightness, max: 0.01}
        - {variant: coupled, metric: closure:joint1, max: 0.01}
        - {variant: coupled, metric: closure:joint2, max: 0.01}
        - {variant: coupled, metric: closure:joint4, max: 0.01}
    - text: The line follows the push (with a slight movement in z).
      checks:
        - {variant: coupled, metric: ee_align_push, min: 0.9}
    - text: The uncoupled robot shows no such coordination.
      checks:
        - {variant: uncoupled, metric: ee_straightness, above: coupled, factor: 10}
  note: >-
    The line runs along the active joints' mobility J_a M_a⁻¹ J_aᵀ f (|cos| = 0.9999), which at
    q_ready is 21° from the push (|cos| 0.93): the paper's "slight movement in z" is this tilt.
