# Bring your own arm (docs/byo.md): Franka Emika Panda (Menagerie franka_emika_panda)
# Free oscillation from the model's home keyframe under Eq. (1) exactly: no gravity,
# Coriolis/centrifugal terms cancelled, every joint given an initial velocity. Coupled
# K = 50·M(q0) (scaled_inertia in configuration mode: K = 50·M(q), equal to 50·M(q0) at the start; with the bias cancelled q̈ = −50(q − q0) exactly) vs uncoupled diag(50).
# Timestep 0.1 ms: diag(50) puts the wrist modes at up to ~280 rad/s (xstiff modes); RK4's
# energy error per step grows like (ω·h)^6, so at ω·h = 0.028 the drift over 3 s stays near
# 1e-7, where 1 ms (ω·h = 0.28) loses ~1e-2.
description: >-
  Franka Emika Panda (Menagerie franka_emika_panda) — free oscillation from the home keyframe, K = 50·M(q0) coupled vs diag(50) uncoupled,
  no gravity, Coriolis cancelled.
model: ../../models/menagerie/panda.xml
duration: 3.0
timestep: 0.0001
integrator: RK4
gravity: false
cancel_bias: true
initial:
  # the home keyframe's arm; its fingers (0.04 m, on their limit) half open: the arm's motion
  # drags them through the inertia coupling, and at 0.04 m their limit acted (4e-5 N, every
  # step of the uncoupled run), which makes a free oscillation's metrics not decidable
  q: [0, 0, 0, -1.57079, 0, 1.57079, -0.7853, 0.02, 0.02]
  qd: [0.1, -0.1, 0.1, -0.1, 0.1, -0.1, 0.1, 0, 0]
record:
  rate: 1000
  # Menagerie's Panda has no site: record.site names the body `hand`, and ee:x|y|z follow its
  # frame origin (the flange). No wrapper file is needed any more.
  site: hand

variants:
  coupled:
    # derived: `xstiff modes models/menagerie/panda.xml --stiffness scaled_inertia --lambda 50 --mode configuration --at 0,0,0,-1.57079,0,1.57079,-0.7853,0.02,0.02` predicts freq_spread 0; bound = P + 0.01
    # (K = 50·M(q0): every ω_i = √50, the spread 9e-16 is round-off). The margin 0.01 is the
    # coupled gate of every shipped scenario (docs/byo.md, step 3): it admits the sine fit's own error over 3 s at 1 kHz
    # (measured 2e-12); a spread of 0.01 is still one frequency.
    stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
    expect:
      fit_min: {min: 0.999}
      freq_spread: {max: 0.01}
  uncoupled:
    # derived: `xstiff modes models/menagerie/panda.xml --stiffness diagonal --k 50 --at 0,0,0,-1.57079,0,1.57079,-0.7853,0.02,0.02` predicts freq_spread 1.13; bound = P × 0.5
    # (the diag(50) modes at q0 span 3.79–21.7 rad/s), rounded down to two digits. Half, because
    # freq_spread is the spread of each joint's fitted frequency, not of the modes: a joint whose
    # velocity one mode dominates fits that mode's ω, so the measured value may fall short of the
    # modal one (docs/byo.md, "Arms tried"; measured 1.40 here). Half still lies far above the coupled 0.01.
    stiffness: {law: diagonal, k: 50}
    expect:
      freq_spread: {min: 0.56}
