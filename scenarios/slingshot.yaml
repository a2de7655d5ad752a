# §3.1, the slingshot: "the robot's end-effector can be drawn back and released. The
# end-effector will then move along a vector that is opposite to the drawing direction."
# The virtual human's hand (a 300 N/m spring-damper on the flange) draws it 5 cm back along a
# line, slowly (2 s, smooth), holds it 1.5 s and lets go; then free motion. Same robot, joints
# and λ as the push (fig03_04_push.yaml): the Panda behind its joint-velocity interface runs
# the virtual system of Eq. (6)-(7) on joints 1, 2 and 4 with λ_s = 10.
#
# What to expect (docs/panda.md, "Slingshot"): with K = λ·M the hold is a static balance
# λ·M·δq̂ = Jᵀf, so after the release every active joint is harmonic at √λ on the line δq̂:
# the flange retraces what the hand drew (release_angle_to_displacement ≈ 0), which is the
# drawing direction as far as the stiff hand kept the flange on its line. It is NOT opposite
# to the hand's force: δx = J M⁻¹ Jᵀ f / λ, so the force and the motion differ by the angle the
# mobility J M⁻¹ Jᵀ turns f (release_angle_to_force). diag(λ) and diag(K_c) share the static
# balance, but their release is three modes: the flange starts off the drawn line.
description: >-
  Slingshot on the Panda (joints 1, 2, 4, λ = 10): the flange drawn 5 cm back along x,
  held and released; coupled K = 10·M(q) vs diag(10) and diag(10·M(q0)).
model: ../models/panda.xml
duration: 10.0
timestep: 0.001
integrator: Euler     # mj_step1/2 around the 1 kHz control tick (no RK4 there)
initial:
  q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
joints: [joint1, joint2, joint4]
virtual: {}
interactions:
  - guide: {site: ee, path: line, offset: [-0.05, 0, 0], start: 0.1, draw: 2.0, hold: 1.5, ramp: 0.05,
            stiffness: 300, damping: 30}
# Measured over the 5 draw directions x 2 poses (docs/panda.md, "Slingshot"):
#   coupled:       release_angle_to_displacement 0.09-0.62 deg, to the draw 0.3-7.0 deg (the
#                  diagonals lag most), to the force 2.8-37 deg; ee_straightness <= 0.0013
#   soft hand:     to the displacement 0.2-1.25 deg, to the draw 1.3-19.7 deg
#   uncoupled:     to the displacement 0.97-50 deg, straightness 0.0026-0.60
#   twin_diagonal: to the displacement 2.3-33 deg, straightness 0.0045-0.55
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration}
    expect:
      release_angle_to_displacement: {max: 2.0}  # Eq. (6): back along δq̂ exactly; 3x the worst measured
      ee_straightness: {max: 0.01}               # a line, as after a push (fig03_04_push.yaml)
      limit_violations: {max: 0}
  uncoupled:
    stiffness: {law: diagonal, k: 10}
    expect:
      limit_violations: {max: 0}
  twin_diagonal:
    stiffness: {law: uncoupled_twin, lambda: 10, match: diagonal}
    expect:
      limit_violations: {max: 0}
  # the draw as a force rather than a displacement: a hand 10x softer (30 N/m) than the robot's
  # Cartesian stiffness λ·(J M⁻¹ Jᵀ)⁻¹ (≈ 140 N/m along x at q_ready) lets the flange go where
  # the mobility sends the pull
  coupled_soft_hand:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration}
    interactions:
      - guide: {site: ee, path: line, offset: [-0.05, 0, 0], start: 0.1, draw: 2.0, hold: 1.5, ramp: 0.05,
                stiffness: 30, damping: 10}
    expect:
      release_angle_to_displacement: {max: 2.0}  # the same law: the softer hand only changes δq̂
      limit_violations: {max: 0}
sweep:
  draw:
    values: [[-0.05, 0, 0], [0, -0.05, 0], [0, 0, -0.05], [-0.03536, 0, -0.03536], [-0.03536, -0.03536, 0]]
    labels: [x, y, z, xz, xy]
    set: interactions[0].guide.offset
  pose:
    values: [[0, -0.785, 0, -2.356, 0, 1.571, 0.785], [0, -0.3, 0, -1.8, 0, 1.5, 0.785]]
    labels: [q_ready, reach]
    set: initial.q

# "Opposite to the drawing direction" is read as within 5 deg (cos 5° = 0.996, a direction
# a person sees as the same line); "back along what was drawn" likewise.
report:
  # the paper-layout figure this file gets (docs/figures.md); §3.1 has no figure number
  figures:
    - {layout: slingshot, file: slingshot, variants: [coupled, uncoupled, twin_diagonal]}
  readme:
    label: "§3.1, slingshot (`scenarios/slingshot.yaml`)"
    numbers: "released, the coupled flange retraces the drawn displacement (≤ {max coupled.release_angle_to_displacement}°), the drawing direction only to {max coupled.release_angle_to_draw}°, never the force (up to {max coupled.release_angle_to_force}°)"
  title: The slingshot — drawn back and released (paper §3.1)
  variants: [coupled, coupled_soft_hand, uncoupled, twin_diagonal]
  metrics: [release_angle_to_draw, release_angle_to_displacement, release_angle_to_force, draw_displacement, ee_straightness]
  claims:
    - text: Released, the coupled end effector moves along a vector opposite to the drawing direction (within 5°), in every direction and pose.
      checks:
        - {variant: coupled, metric: release_angle_to_draw, max: 5}
    - text: It moves back along the displacement it was drawn (within 5°), on a line, whatever the direction, the pose or the hand.
      checks:
        - {variant: coupled, metric: release_angle_to_displacement, max: 5}
        - {variant: coupled_soft_hand, metric: release_angle_to_displacement, max: 5}
        - {variant: coupled, metric: ee_straightness, max: 0.01}
    - text: Uncoupled (diag(λ) or diag(K_c)), the release leaves the drawn line (3x the coupled angle or more).
      checks:
        - {variant: uncoupled, metric: release_angle_to_displacement, above: coupled, factor: 3}
        - {variant: twin_diagonal, metric: release_angle_to_displacement, above: coupled, factor: 3}
  note: >-
    With K = λ·M the hold is the static balance λ·M·δq̂ = Jᵀf and the release is harmonic on
    δq̂, so the flange retraces the displacement δx = J·δq̂ exactly (0.09-0.62°; 1.25° with a
    soft hand). The drawing direction is only as good as the hand's hold on its line: the
    flange lags off it where the robot's Cartesian stiffness λ·(J M⁻¹ Jᵀ)⁻¹ is anisotropic
    (the diagonal draws, 5.5-7.0° with a 300 N/m hand; up to 19.7° with a 30 N/m one), and
    the motion is never opposite to the hand's force (2.8-37°): δx = J M⁻¹ Jᵀ f / λ. Along y
    (joint 1 nearly alone, one mode) and in x-z at q_ready the uncoupled release is close to
    straight back too.
