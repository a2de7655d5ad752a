# Fair comparisons (issue 13) for Fig. 10-11: the optimal throw of the double pendulum
# (T = 1 s, |θ̇| ≤ 2 rad/s, from rest at q0 = [0, 0]) with K_c = 50·M(q0) against the
# uncoupled twins of K_c (law uncoupled_twin, docs/stiffness.md) instead of diag(50).
# Settings as fig10_11_double_pendulum_throw, 8 multistarts.
description: >-
  Fair comparisons for Fig. 10-11: optimal double-pendulum throw, T = 1 s, theta_dot_max = 2 rad/s,
  K = 50·M(q0) vs its four uncoupled twins.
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

# Every variant: Ipopt succeeded and the MuJoCo replay reaches the optimiser's speed within
# 2 %, as in fig10_11_double_pendulum_throw. The speed bands are the best of 8 starts.
variants:
  # as fig10_11 (8.06 m/s)
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    expect:
      ipopt_status: {max: 1}
      replay_speed_error: {max: 0.02}
      ee_speed_final: {min: 7.8, max: 8.4}
  # as fig10_11 (9.00 m/s)
  uncoupled:
    stiffness: {law: diagonal, k: 50}
    expect:
      ipopt_status: {max: 1}
      replay_speed_error: {max: 0.02}
  # diag(71.8, 9.1): the slowest throw (6.37 m/s), both links peak at T (not proximo-distal),
  # 5 switches like the coupled throw. Band: disjoint from the coupled one.
  twin_diagonal:
    stiffness: {law: uncoupled_twin, lambda: 50, match: diagonal}
    expect:
      ipopt_status: {max: 1}
      replay_speed_error: {max: 0.02}
      ee_speed_final: {min: 6.0, max: 7.0}
  # The throw starts at rest at q_ref: no initial deflection or velocity to match. The
  # direction is a choice: [1, 0], the whole arm swung about the shoulder as one link, so
  # k = K_c(1,1) = 71.8.
  twin_energy:
    stiffness: {law: uncoupled_twin, lambda: 50, match: energy, direction: [1, 0]}
    expect:
      ipopt_status: {max: 1}
      replay_speed_error: {max: 0.02}
  # 55.8·I
  twin_frobenius:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
    expect:
      ipopt_status: {max: 1}
      replay_speed_error: {max: 0.02}
  # 79.0·I: the same lowest mode as the coupled K
  twin_lowest_frequency:
    stiffness: {law: uncoupled_twin, lambda: 50, match: lowest_frequency}
    expect:
      ipopt_status: {max: 1}
      replay_speed_error: {max: 0.02}

# The paper's throw claims, each against each twin: only the coupled K throws proximo-distally
# (the twin does not), coupling gives the faster throw, and the coupled swing-up is the more
# coordinated one (the twin switches at least 1.5 times as often).
report:
  readme:
    label: "fair twins of the throw (`fair_throw_twins.yaml`)"
    numbers: "no throw claim survives all four twins (`docs/fair_comparisons.md`): twin energy throws at {twin_energy.ee_speed_final} m/s against coupled {coupled.ee_speed_final}"
  title: Fair comparisons for Figs. 10-11 — the coupled throw against its uncoupled twins
  variants: [coupled, uncoupled, twin_diagonal, twin_energy, twin_frobenius, twin_lowest_frequency]
  metrics: [ee_speed_final, proximo_distal, link_speed_peak_time:joint1, link_speed_peak_time:joint2, control_switches, kinetic_fraction_final, ipopt_status]
  claims:
    - text: "Proximo-distal only with coupling, against twin diagonal."
      checks:
        - {variant: coupled, metric: proximo_distal, min: 1}
        - {variant: twin_diagonal, metric: proximo_distal, max: 0}
    - text: "Coupling gives the faster throw, against twin diagonal."
      checks:
        - {variant: coupled, metric: ee_speed_final, above: twin_diagonal}
    - text: "Coupling gives the more coordinated swing-up (fewer switches), against twin diagonal."
      checks:
        - {variant: twin_diagonal, metric: control_switches, above: coupled, factor: 1.5}
    - text: "Proximo-distal only with coupling, against twin energy (d = [1, 0])."
      checks:
        - {variant: coupled, metric: proximo_distal, min: 1}
        - {variant: twin_energy, metric: proximo_distal, max: 0}
    - text: "Coupling gives the faster throw, against twin energy."
      checks:
        - {variant: coupled, metric: ee_speed_final, above: twin_energy}
    - text: "Coupling gives the more coordinated swing-up, against twin energy."
      checks:
        - {variant: twin_energy, metric: control_switches, above: coupled, factor: 1.5}
    - text: "Proximo-distal only with coupling, against twin frobenius."
      checks:
        - {variant: coupled, metric: proximo_distal, min: 1}
        - {variant: twin_frobenius, metric: proximo_distal, max: 0}
    - text: "Coupling gives the faster throw, against twin frobenius."
      checks:
        - {variant: coupled, metric: ee_speed_final, above: twin_frobenius}
    - text: "Coupling gives the more coordinated swing-up, against twin frobenius."
      checks:
        - {variant: twin_frobenius, metric: control_switches, above: coupled, factor: 1.5}
    - text: "Proximo-distal only with coupling, against twin lowest_frequency."
      checks:
        - {variant: coupled, metric: proximo_distal, min: 1}
        - {variant: twin_lowest_frequency, metric: proximo_distal, max: 0}
    - text: "Coupling gives the faster throw, against twin lowest_frequency."
      checks:
        - {variant: coupled, metric: ee_speed_final, above: twin_lowest_frequency}
    - text: "Coupling gives the more coordinated swing-up, against twin lowest_frequency."
      checks:
        - {variant: twin_lowest_frequency, metric: control_switches, above: coupled, factor: 1.5}
  note: >-
    Against diag(K_c) coupling wins on speed (8.06 against 6.37 m/s) and on order (both of the
    twin's links peak at T), but not on coordination: both switch 5 times. The three k·I twins
    are much stiffer at the distal joint (55.8 to 79 against 9.1 N·m/rad) and throw faster
    (9.7 to 12.1 m/s) and proximo-distally too; against them coupling keeps only the simpler
    control (5 switches against 14 to 18). The energy twin's direction [1, 0] is a choice: the
    throw starts at rest at q_ref, with no deflection to match.
