# Bring your own arm (docs/byo.md): Kinova Gen3 (Menagerie kinova_gen3)
# Free oscillation from the model's home keyframe under Eq. (1) exactly: no gravity,
# Coriolis/centrifugal terms cancelled, every joint given an initial velocity. Coupled
# K = 50·M(q0) (scaled_inertia in configuration mode: K = 50·M(q), equal to 50·M(q0) at the start; with the bias cancelled q̈ = −50(q − q0) exactly) vs uncoupled diag(50).
# Timestep 0.1 ms: diag(50) puts the wrist modes at up to ~280 rad/s (xstiff modes); RK4's
# energy error per step grows like (ω·h)^6, so at ω·h = 0.028 the drift over 3 s stays near
# 1e-7, where 1 ms (ω·h = 0.28) loses ~1e-2.
description: >-
  Kinova Gen3 (Menagerie kinova_gen3) — free oscillation from the home keyframe, K = 50·M(q0) coupled vs diag(50) uncoupled,
  no gravity, Coriolis cancelled.
model: ../../models/menagerie/gen3.xml
duration: 3.0
timestep: 0.0001
integrator: RK4
gravity: false
cancel_bias: true
initial:
  q: [0, 0.26179939, 3.14159265, -2.26892803, 0, 0.95993109, 1.57079633]
  qd: [0.1, -0.1, 0.1, -0.1, 0.1, -0.1, 0.1]
record:
  rate: 1000
  site: pinch_site

variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
    expect:
      fit_min: {min: 0.999}
      freq_spread: {max: 0.01}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
    expect:
      freq_spread: {min: 0.5}
