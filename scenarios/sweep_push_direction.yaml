# Beyond Figs. 3-4: the push experiment over the push direction. Eq. (6) with K = λ·M(q)
# makes every active joint harmonic at √λ along M⁻¹Jᵀf for ANY force, so the coupled robot
# should move on a line whatever the direction of the push; with diag(λ) the motion is a mix
# of three modes for every direction. Same robot, joints, push and λ as fig03_04_push.yaml;
# only the direction is swept (x, y, z and the diagonal x+z, unit vectors).
description: >-
  Push direction sweep on the Panda (joints 1, 2, 4, λ = 10): coupled K = 10·M(q) vs
  diagonal K = diag(10), pushes along x, y, z and (x+z)/√2.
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
  coupled:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration, joints: [joint1, joint2, joint4]}
    # Measured: directedness_q 5e-7 to 4e-6 (a line in joint space, exact up to tracking);
    # ee_straightness 0.001-0.0097, the most for y, whose push turns joint 1 and swings the
    # flange on an arc about the base axis (joint space stays a line).
    expect:
      directedness_q: {max: 1.0e-4}      # 25x the worst measured: a line in joint space, Eq. (6)
      ee_straightness: {max: 0.02}       # the y arc's 0.0097 with 2x slack; no line gives > 0.05
      ee_align_mobility: {min: 0.99}     # along J_a M_a⁻¹ J_aᵀ f, as for the x push
      limit_violations: {max: 0}
  # Measured: directedness_q 0.055-0.78, closure 1.4-2.0: three modes for every direction.
  uncoupled:
    stiffness: {law: diagonal, k: 10, joints: [joint1, joint2, joint4]}
    expect:
      directedness_q: {min: 0.02}        # no joint-space line: 200x the coupled bound
      closure:joint2: {min: 0.5}         # no common period (a closed orbit gives ≈ 0)
      limit_violations: {max: 0}
sweep:
  push:
    values: [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.7071067811865476, 0, 0.7071067811865476]]
    labels: [x, y, z, xz]
    set: interactions[0].push.direction

report:
  readme:
    label: "push-direction sweep (beyond)"
    numbers: "coupled: a joint-space line for x, y, z, xz pushes (directedness ≤ {max coupled.directedness_q|1}); at the flange a y push is nearly straight uncoupled too ({uncoupled_push=y.ee_straightness} vs {coupled_push=y.ee_straightness})"
  title: Pushing the Panda in any direction (beyond the paper)
  metrics: [ee_straightness, directedness_q, ee_align_mobility, ee_align_push, closure:joint2]
  claims:
    - text: Whatever the direction of the push, the coupled robot moves back and forth along a line.
      checks:
        - {variant: coupled, metric: ee_straightness, max: 0.01}
    - text: The uncoupled robot moves on no line, for any direction (10x less straight at the flange).
      checks:
        - {variant: uncoupled, metric: ee_straightness, above: coupled, factor: 10}
    - text: In joint space the contrast holds for every direction (1000x less directed uncoupled).
      checks:
        - {variant: uncoupled, metric: directedness_q, above: coupled, factor: 1000}
  note: >-
    A push along y mostly turns joint 1, which swings the uncoupled robot's flange nearly on a
    line too (straightness 0.051, 5x the coupled 0.0097): at the flange the contrast is weakest
    there, in joint space it is 13000x.
