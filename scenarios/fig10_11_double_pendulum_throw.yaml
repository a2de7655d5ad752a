# Fig. 10-11 (paper §5.1): the optimal throw of the elastic double pendulum, Eq. (13)-(14).
# Maximise the end-effector speed ‖J(q(T)) q̇(T)‖ at T = 1 s with |θ̇| ≤ 2 rad/s, from rest at
# q0 = [0, 0] (hanging) with θ0 balancing gravity; K = 50·M(q0) (coupled) vs diag(50, 50).
description: >-
  Fig. 10-11: optimal double-pendulum throw, T = 1 s, theta_dot_max = 2 rad/s,
  K = 50·M(q0) vs K = diag(50, 50).
model: ../models/double_pendulum.xml
timestep: 0.001
integrator: RK4
gravity: true
initial:
  q: [0, 0]
optimal_control:
  T: 1.0
  N: 100
  theta_dot_max: 2.0
  objective: speed
  hessian: exact
  guess: random
  seed: 1
  multistart: 8

# Every variant: Ipopt succeeded (status 0, or 1 = acceptable), the defects are closed, and the
# MuJoCo replay (1 ms RK4, θ in d->act, spring from the stiffness plugin) reaches the optimiser's
# final speed within the issue's 2 %; both throws beat a rigid arm (2.04 m/s at q0).
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    expect:
      ipopt_status: {max: 1}
      constraint_violation: {max: 1.0e-6}
      replay_speed_error: {max: 0.02}
      ee_speed_ratio: {min: 1.0}
      # NOT the paper's implication: the coupled throw is the SLOWER one. Best of 8 starts:
      # 8.06 m/s here against 9.00 m/s uncoupled; the two bands are disjoint, so a change that
      # reversed the order would fail here.
      ee_speed_final: {min: 7.8, max: 8.4}
      # reproduces: bang-bang on both joints (99 % of the grid at ±θ̇_max, 4 switches in all),
      # at most one switch per joint and half-period of the single resonance √50·T/π ≈ 2.3 (+1)
      control_at_bound_fraction: {min: 0.9}
      control_switches: {max: 8}
      # reproduces: link 1 peaks before link 2 (0.925 s, 0.995 s), a proximo-distal sequence
      proximo_distal: {min: 1}
      # reproduces: almost all energy is kinetic at T (0.950 of kinetic + spring)
      kinetic_fraction_final: {min: 0.9}
      # "E_cross,1 almost zero in the last phase" reproduces only in part: over the last quarter
      # it averages 1.9 J against 12.8 J for E_cross,2, but peaks at 9.2 J (t = 0.75 s) and is
      # 4.1 J at T. Bound: the mean into the proximal joint stays well below the distal one's.
      e_cross_last_quarter_mean:joint1: {max: 4.0}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
    expect:
      ipopt_status: {max: 1}
      constraint_violation: {max: 1.0e-6}
      replay_speed_error: {max: 0.02}
      ee_speed_ratio: {min: 1.0}
      # the faster throw (9.00 m/s): joint 2 whips at its fast mode (≈ 36 rad/s) up to 44 rad/s
      ee_speed_final: {min: 8.7}
      # reproduces "bang-bang as well" but uncoordinated: 13 switches (joint 2: 10), more than
      # the coupled bound of 8
      control_at_bound_fraction: {min: 0.9}
      control_switches: {min: 9}
      # E_cross ≡ 0 for a diagonal K (throw_energies.h)
      e_cross_last_quarter:joint1: {max: 1.0e-12}

# The paper's claims (judged by `xstiff report`, not gated).
report:
  readme:
    label: "Figs. 10-11, double-pendulum throw"
    numbers: "coupled: bang-bang, proximo-distal, {coupled.control_switches|1} switches (uncoupled {uncoupled.control_switches}); but the uncoupled throw is faster ({uncoupled.ee_speed_final} vs {coupled.ee_speed_final} m/s); E_cross,1 peaks in the last quarter (ratio {coupled.e_cross_last_quarter_ratio:joint1})"
  # the paper-layout figure this file gets (docs/figures.md)
  figures:
    - {paper: [10, 11], layout: throw, file: fig10_11, variants: [coupled, uncoupled]}
  title: Optimal throw of the elastic double pendulum
  metrics: [ee_speed_final, ee_speed_rigid_bound, control_switches, control_at_bound_fraction, proximo_distal, link_speed_peak_time:joint1, link_speed_peak_time:joint2, kinetic_fraction_final, e_cross_last_quarter_mean:joint1, e_cross_last_quarter_ratio:joint1, ipopt_status, ipopt_iterations]
  claims:
    - text: With K = 50·M(q0) the optimal throw is a bang-bang, proximo-distal sequence (link 1 peaks before link 2).
      checks:
        - {variant: coupled, metric: control_at_bound_fraction, min: 0.9}
        - {variant: coupled, metric: proximo_distal, min: 1}
    - text: Almost all of link 2's potential energy becomes kinetic energy at the end.
      checks:
        - {variant: coupled, metric: kinetic_fraction_final, min: 0.9}
    # "almost no energy flow back": read as the largest |E_cross,1| of the last quarter being at
    # most half of its peak over the throw (e_cross_last_quarter_ratio, docs/optimal_control.md)
    - text: In the last phase almost no energy flows back to joint 1 through the cross-coupling (E_cross,1 almost zero).
      checks:
        - {variant: coupled, metric: e_cross_last_quarter_ratio:joint1, max: 0.5}
    - text: The uncoupled system is excited at several frequencies, an uncoordinated swing-up (more control switches).
      checks:
        - {variant: uncoupled, metric: control_switches, above: coupled, factor: 1.5}
    - text: Coupling gives the better (faster) throw.
      checks:
        - {variant: coupled, metric: ee_speed_final, above: uncoupled}
  note: >-
    The paper implies but does not state that the coupled throw is faster; here the uncoupled
    optimum reaches the higher end-effector speed (≈ 9.0 vs 8.06 m/s), in every cell of the
    λ × T sweep as well (`sweep_throw_lambda_T`). Coupling buys a simpler, coordinated motion,
    not speed. Details in docs/optimal_control.md.
