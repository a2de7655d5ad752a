# Figs. 7-8 under a real robot's sensing (issue 18): the joint-2 hold of fig07_08_energy_transfer.yaml, with the virtual system fed a noisy,
# filtered external-torque estimate instead of the exact Jᵀf. franka_interface.md:
# tau_ext_hat_filtered is "filtered", its filter and noise are undocumented. Stated assumptions:
# white noise of σ N·m on every joint at the 1 kHz tick (seeded: virtual.seed), through a
# first-order low-pass at 10 Hz; σ swept from 0 to 1 N·m to find where each claim breaks.
# No expectations beyond the robot's limits: the sweep is meant to cross the breaking point.
description: >-
  Energy transfer from q2 to q4 on the Panda (joints 2, 4, λ = 10) with a noisy external-torque
  estimate: white noise σ = 0-1 N·m, 10 Hz first-order filter; coupled K = 10·M(q) vs diag(10).
model: ../../models/panda.xml
duration: 10.0
timestep: 0.001
integrator: Euler
initial:
  q: [0, -0.885, 0, -2.356, 0, 1.571, 0.785]
joints: [joint2, joint4]
virtual: {tau_ext_filter: 10, tau_ext_noise: 0, seed: 1}
interactions:
  - hold: {joint: joint2, trigger: {event: zero_crossing, joint: joint2, after: 1.0},
           duration: 0.5, stiffness: 300, damping: 15, ramp: 0.15}
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 10, mode: configuration, q_ref: [-0.785, -2.356]}
    expect: {limit_violations: {max: 0}}
  uncoupled:
    stiffness: {law: diagonal, k: 10, q_ref: [-0.785, -2.356]}
    expect: {limit_violations: {max: 0}}
sweep:
  noise:
    values: [0, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
    set: virtual.tau_ext_noise

report:
  readme:
    label: "noisy torque estimate, energy transfer"
    numbers: "the transfer to q4 holds up to {upto 1}; at higher noise the run aborts on an acceleration limit, as the robot would"
  figures: [7, 8]
  title: Energy transfer from q2 to q4, with a noisy torque estimate (noise tolerance)
  metrics: [distal_share_before, distal_share_after, closure:joint4]
  claims:
    - text: Excited along q2 and held at the right time, the coupled robot's oscillation moves to the distal joint q4.
      checks:
        - {variant: coupled, metric: distal_share_before, max: 0.1}
        - {variant: coupled, metric: distal_share_after, min: 0.9}
