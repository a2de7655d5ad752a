# Figs. 7-8 (paper §3.4): joints 2 and 4 only. The robot is drawn back on joint 2 (q̂0 is 0.1 rad
# away from where it rests) and let go at t = 0, so the motion is dominated by q2; a hand then
# holds joint 2 as it passes its equilibrium (its speed peak) for 0.4 s. Claim: afterwards the
# oscillation is dominated by the distal joint q4 — the coupling passes q2's energy on.
description: >-
  Figs. 7-8 — energy transfer on joints 2 and 4: a q2-dominated oscillation, joint 2 held at
  its equilibrium crossing; coupled K = 10·M(q) vs diag(10).
model: ../models/panda.xml
duration: 10.0
timestep: 0.001
integrator: Euler
initial:
  q: [0, -0.885, 0, -2.356, 0, 1.571, 0.785]
virtual: {}
interactions:
  - hold: {joint: joint2, trigger: {event: zero_crossing, joint: joint2, after: 1.0},
           duration: 0.5, stiffness: 300, damping: 15, ramp: 0.15}
variants:
  # K = 10·M(q) makes every direction a mode: q2 alone oscillates alone; holding it as it passes
  # equilibrium hands its momentum to q4 through M⁻¹ (Δq̂̇4 = −(M⁻¹)₄₂/(M⁻¹)₂₂·q̂̇2), and q4 then
  # oscillates alone. Energy E_i = ½M_ii q̇_i² + ½K_ii δ_i² (docs/panda.md). Measured: share
  # 6e-6 before, 0.962 after; closure 3e-5 / 4e-6.
  coupled:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration, joints: [joint2, joint4],
                q_ref: [-0.785, -2.356]}
    expect:
      distal_share_before: {max: 0.05}    # "dominated by q2" (theory: 0)
      distal_share_after: {min: 0.9}      # "dominated by the distal joint q4"
      closure:joint4: {max: 0.01}         # q4's oscillation afterwards is still one closed orbit
      limit_violations: {max: 0}          # the grip (ramp 0.15 s) stays inside q̈_max = 7.5 rad/s²
      aborted: {max: 0}
  # diag(10): q2's start already excites q4 (no mode is q2 alone), and the hold moves little.
  # Measured: share 0.51 before, 0.54 after.
  uncoupled:
    stiffness: {law: diagonal, k: 10, joints: [joint2, joint4], q_ref: [-0.785, -2.356]}
    expect:
      distal_share_before: {min: 0.2}     # not q2-dominated even before the hold
      distal_share_after: {max: 0.8}      # no clean transfer to q4
      limit_violations: {max: 0}

# The paper's claims (judged by `xstiff report`, not gated).
report:
  readme:
    label: "Figs. 7-8, energy transfer"
    numbers: "distal energy share {coupled.distal_share_before|1} → {coupled.distal_share_after} after holding q2 (uncoupled {uncoupled.distal_share_before} → {uncoupled.distal_share_after})"
  # the paper-layout figure this file gets (docs/figures.md)
  figures:
    - {paper: [7, 8], layout: energy_transfer, file: fig07_08, variants: [coupled, uncoupled]}
  title: Energy transfer from q2 to q4 by holding a joint
  metrics: [distal_share_before, distal_share_after, closure:joint4, limit_violations, aborted]
  claims:
    - text: Excited along q2 and held at the right time, the coupled robot's oscillation moves to the distal joint q4.
      checks:
        - {variant: coupled, metric: distal_share_before, max: 0.1}
        - {variant: coupled, metric: distal_share_after, min: 0.9}
