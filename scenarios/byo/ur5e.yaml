# Bring your own arm (docs/byo.md): Universal Robots UR5e (Menagerie universal_robots_ur5e)
# Free oscillation from the model's home keyframe under Eq. (1) exactly: no gravity,
# Coriolis/centrifugal terms cancelled, every joint given an initial velocity. Coupled
# K = 50·M(q0) (scaled_inertia in configuration mode: K = 50·M(q), equal to 50·M(q0) at the start; with the bias cancelled q̈ = −50(q − q0) exactly) vs uncoupled diag(50).
# Timestep 0.1 ms: diag(50) puts the wrist modes at up to ~280 rad/s (xstiff modes); RK4's
# energy error per step grows like (ω·h)^6, so at ω·h = 0.028 the drift over 3 s stays near
# 1e-7, where 1 ms (ω·h = 0.28) loses ~1e-2.
description: >-
  Universal Robots UR5e (Menagerie universal_robots_ur5e) — free oscillation from the home keyframe, K = 50·M(q0) coupled vs diag(50) uncoupled,
  no gravity, Coriolis cancelled.
model: ../../models/menagerie/ur5e.xml
duration: 3.0
timestep: 0.0001
integrator: RK4
gravity: false
cancel_bias: true
initial:
  q: [-1.5708, -1.5708, 1.5708, -1.5708, -1.5708, 0]
  qd: [0.1, -0.1, 0.1, -0.1, 0.1, -0.1]
record:
  rate: 1000
  site: attachment_site

variants:
  coupled:
    # derived: `xstiff modes models/menagerie/ur5e.xml --stiffness scaled_inertia --lambda 50 --mode configuration --at -1.5708,-1.5708,1.5708,-1.5708,-1.5708,0` predicts freq_spread 0; bound = P + 0.01
    # (K = 50·M(q0): every ω_i = √50, the spread 5e-16 is round-off). The margin 0.01 is the
    # coupled gate of every shipped scenario (docs/byo.md, step 3): it admits the sine fit's own error over 3 s at 1 kHz
    # (measured 1e-12); a spread of 0.01 is still one frequency.
    stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
    expect:
      fit_min: {min: 0.999}
      freq_spread: {max: 0.01}
  uncoupled:
    # derived: `xstiff modes models/menagerie/ur5e.xml --stiffness diagonal --k 50 --at -1.5708,-1.5708,1.5708,-1.5708,-1.5708,0` predicts freq_spread 1.22; bound = P × 0.5
    # (the diag(50) modes at q0 span 4.48–22.3 rad/s), rounded down to two digits. Half, because
    # freq_spread is the spread of each joint's fitted frequency, not of the modes: a joint whose
    # velocity one mode dominates fits that mode's ω, so the measured value may fall short of the
    # modal one (docs/byo.md, "Arms tried"; measured 1.23 here). Half still lies far above the coupled 0.01.
    stiffness: {law: diagonal, k: 50}
    expect:
      freq_spread: {min: 0.61}
