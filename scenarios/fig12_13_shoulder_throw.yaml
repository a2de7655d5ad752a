# Fig. 12-13 (paper §5.2): the optimal throw of the elastic shoulder/elbow arm (Table 2,
# models/shoulder_arm.xml), T = 0.75 s, from rest at q0 = [0, 0, π/2] (arm to the side, elbow at
# 90°, forearm up) with θ0 balancing gravity; K = 75·M(q0) vs diag(75, 75, 75) (the paper's
# "diag([75, 75])" has one entry too few for three joints).
description: >-
  Fig. 12-13: optimal shoulder/elbow throw, T = 0.75 s, K = 75·M(q0) vs K = diag(75, 75, 75),
  q0 = [0, 0, pi/2].
model: ../models/shoulder_arm.xml
timestep: 0.001
integrator: RK4
gravity: true
initial:
  q: [0, 0, 1.5707963267948966]
# θ̇_max is not stated in the paper: 2 rad/s, the motor limit of §5.1, so the two systems are
# driven alike and the speeds compare with Fig. 10's.
optimal_control:
  T: 0.75
  N: 100
  theta_dot_max: 2.0
  objective: speed
  hessian: exact
  guess: random
  seed: 1
  multistart: 8

# Every variant: Ipopt succeeded, defects closed, replay within 2 % of the optimiser's speed.
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 75, mode: fixed}
    expect:
      ipopt_status: {max: 1}
      constraint_violation: {max: 1.0e-6}
      replay_speed_error: {max: 0.02}
      # NOT reproduced as an advantage: 8.77 m/s coupled against 11.13 m/s uncoupled (best of
      # 8 starts each); disjoint bands, so a reversal would fail here
      ee_speed_final: {min: 8.4, max: 9.2}
      # M(q0) = [* 0 0; 0 * *; 0 * *] makes K_1j = 0: no cross energy into shoulder rotation
      e_cross_last_quarter:shoulder_rotation: {max: 1.0e-9}
      # reproduces "adduction and elbow reach their limits almost simultaneously", in order:
      # adduction peaks at 0.67 s, the elbow at T = 0.75 s
      link_speed_peak_time:shoulder_adduction: {max: 0.72}
      link_speed_peak_time:elbow: {min: 0.74}
      # reproduces "almost all potential energy is converted into kinetic": 0.968 at T
      kinetic_fraction_final: {min: 0.93}
      # bang-bang with few switches (4 in all; uncoupled 9)
      control_at_bound_fraction: {min: 0.9}
      control_switches: {max: 7}
      # does NOT reproduce "almost no energy flow back to joint 2": |E_cross| into adduction
      # peaks in the last quarter (ratio 1.0, 8.8 J). No bound: the report judges the claim.
  uncoupled:
    stiffness: {law: diagonal, k: 75}
    expect:
      ipopt_status: {max: 1}
      constraint_violation: {max: 1.0e-6}
      replay_speed_error: {max: 0.02}
      ee_speed_final: {min: 10.5}
      # less of the energy ends kinetic (0.837): the "uncoordinated swing-up"
      kinetic_fraction_final: {max: 0.9}
      control_switches: {min: 8}

# The paper's claims (judged by `xstiff report`, not gated).
report:
  readme:
    label: "Figs. 12-13, shoulder throw"
    numbers: "proximo-distal coupled throw, {coupled.control_switches|1} switches (uncoupled {uncoupled.control_switches|1}); uncoupled faster ({uncoupled.ee_speed_final|3} vs {coupled.ee_speed_final} m/s); energy flows back to adduction in the last quarter (ratio {coupled.e_cross_last_quarter_ratio:shoulder_adduction})"
  # the paper-layout figure this file gets (docs/figures.md)
  figures:
    - {paper: [12, 13], layout: throw, file: fig12_13, variants: [coupled, uncoupled]}
  title: Optimal throw of the shoulder/elbow arm
  metrics: [ee_speed_final, control_switches, control_at_bound_fraction, link_speed_peak_time:shoulder_adduction, link_speed_peak_time:elbow, kinetic_fraction_final, e_cross_last_quarter:shoulder_adduction, e_cross_last_quarter_ratio:shoulder_adduction, e_cross_last_quarter:shoulder_rotation, ipopt_status, ipopt_iterations]
  claims:
    - text: With K = 75·M(q0) the throw is a proximo-distal sequence (upper arm peaks before the elbow).
      checks:
        - {variant: coupled, metric: link_speed_peak_time:shoulder_adduction, max: 0.72}
        - {variant: coupled, metric: link_speed_peak_time:elbow, min: 0.74}
    - text: In the last 0.25 s almost all potential energy is converted into kinetic energy.
      checks:
        - {variant: coupled, metric: kinetic_fraction_final, min: 0.9}
    # "almost no energy flow back": read as the largest |E_cross,2| of the last quarter being at
    # most half of its peak over the throw (e_cross_last_quarter_ratio, docs/optimal_control.md)
    - text: Viewing the cross-coupling energy terms, there is almost no energy flow back to joint 2 (shoulder adduction).
      checks:
        - {variant: coupled, metric: e_cross_last_quarter_ratio:shoulder_adduction, max: 0.5}
    - text: The coupled throw avoids the resonant, uncoordinated excitation of the series-elastic arm.
      checks:
        - {variant: uncoupled, metric: control_switches, above: coupled, factor: 1.5}
    - text: Coupling gives the better (faster) throw.
      checks:
        - {variant: coupled, metric: ee_speed_final, above: uncoupled}
  note: >-
    As for the double pendulum, the uncoupled optimum is faster (≈ 11.1 vs 8.8 m/s): the
    paper's qualitative picture reproduces, a speed advantage of coupling does not.
