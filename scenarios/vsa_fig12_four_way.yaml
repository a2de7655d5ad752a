# Issue 30 on Fig. 12's throw (shoulder/elbow arm, T = 0.75 s, θ̇_max = 2 rad/s), four ways with
# equal bounds, as scenarios/vsa_fig10_four_way.yaml does for Fig. 10:
#   fixed coupled      K = 75·M(q0)
#   fixed uncoupled    K = k·I, the Frobenius twin of 75·M(q0) (k = c·λ, c = ‖M(q0)‖_F/√3 = 0.599955 kg·m²)
#   coupled VSA        λ ∈ [37.5, 150] 1/s² (0.5 to 2 times the paper's, as for Fig. 10)
#   uncoupled VSA      k ∈ [37.5, 150]·c N·m/rad
# slow w_max = λ0 per second (the range in 1.5 s), fast = 20·λ0 (75 ms); 4 starts each.
description: >-
  Issue 30: Fig. 12 throw, fixed coupled / fixed uncoupled (Frobenius twin) / coupled VSA /
  uncoupled VSA, lambda in [37.5, 150], slow and fast w_max.
model: ../models/shoulder_arm.xml
timestep: 0.001
integrator: RK4
gravity: true
initial:
  q: [0, 0, 1.5707963267948966]
optimal_control:
  T: 0.75
  N: 100
  theta_dot_max: 2.0
  objective: speed
  hessian: exact
  guess: random
  seed: 1
  multistart: 4
  # s and w in units of their bounds (docs/optimal_control.md, "Variable stiffness": scaling).
  # Measured 2026-12-25 against Ipopt's own scaling: every design here ends at the same optimum
  # (within 1e-6) but the fast uncoupled one, which finds a better resolved optimum, 29.57 m/s
  # (replayed 29.51) against 25.03, in 1477 iterations over its 4 starts instead of 8291.
  # The fixed springs have no stiffness columns: the key leaves them as they were.
  scaling: bounds
expect:
  ipopt_status: {max: 1}
  # 1e-5, not the 1e-6 of the fixed throws: the fast coupled VSA's optimum ends at 1.1e-6
  # (Ipopt's tol is on the scaled problem; λ switching up to 150 1/s² scales the defects)
  constraint_violation: {max: 1.0e-5}

variants:
  fixed_coupled:
    stiffness: {law: scaled_inertia, lambda: 75, mode: fixed}
  fixed_uncoupled:
    stiffness: {law: uncoupled_twin, lambda: 75, match: frobenius}
  vsa_coupled_slow:
    stiffness: {law: scaled_inertia, lambda: 75, mode: fixed}
    optimal_control: {vsa: {kind: coupled, min: 37.5, max: 150, w_max: 75}}
  vsa_coupled_fast:
    stiffness: {law: scaled_inertia, lambda: 75, mode: fixed}
    optimal_control: {vsa: {kind: coupled, min: 37.5, max: 150, w_max: 1500}}
  vsa_uncoupled_slow:
    stiffness: {law: uncoupled_twin, lambda: 75, match: frobenius}
    optimal_control: {vsa: {kind: uncoupled_common, min: 22.498, max: 89.993, w_max: 44.997}}
  vsa_uncoupled_fast:
    stiffness: {law: uncoupled_twin, lambda: 75, match: frobenius}
    optimal_control: {vsa: {kind: uncoupled_common, min: 22.498, max: 89.993, w_max: 899.93}}
  # uncoupled_each (a k_i(t) per joint) is Fig. 10's (scenarios/vsa_fig10_four_way.yaml): here it
  # costs 74 s (slow) and over 10 min (fast: 1400-2600 iterations a start, 40.8-46.3 m/s, not
  # resolved by the grid), measured 2026-12-25 with Ipopt's own scaling; docs/optimal_control.md

report:
  figure_width: text
  figures:
    - {layout: variable_stiffness, file: vsa_fig12,
       variants: [vsa_coupled_slow, vsa_uncoupled_slow, vsa_coupled_fast, vsa_uncoupled_fast, fixed_coupled, fixed_uncoupled]}
  readme:
    label: "Variable stiffness: Fig. 12 four ways"
    numbers: "fixed {fixed_coupled.ee_speed_replay|3} coupled vs {fixed_uncoupled.ee_speed_replay|3} uncoupled m/s; slow VSA {vsa_coupled_slow.ee_speed_replay|3} vs {vsa_uncoupled_slow.ee_speed_replay|3}; fast VSA {vsa_coupled_fast.ee_speed_replay|3} vs {vsa_uncoupled_fast.ee_speed_replay|3}"
  title: "Beyond the paper: variable stiffness — Fig. 12 four ways"
  summary: >-
    The shoulder/elbow throw (T = 0.75 s, θ̇_max = 2 rad/s, 4 starts) with equal bounds:
    λ ∈ [37.5, 150] 1/s², and for the uncoupled springs k = 0.599955·λ, the Frobenius twin.
    Fixed springs: {fixed_coupled.ee_speed_replay|4} m/s coupled, {fixed_uncoupled.ee_speed_replay|4}
    uncoupled. A slow mechanism (the whole range in 1.5 s): coupled VSA
    {vsa_coupled_slow.ee_speed_replay|4}, uncoupled {vsa_uncoupled_slow.ee_speed_replay|4} with one
    common k(t). A fast one (75 ms): {vsa_coupled_fast.ee_speed_replay|4} and
    {vsa_uncoupled_fast.ee_speed_replay|4}, with the stiffness mechanism doing
    {vsa_coupled_fast.vsa_stiffness_work|3} J of work against the motors'
    {vsa_coupled_fast.vsa_motor_work|3} J (coupled). The multistart spread is wide on this arm
    (multistart_speed_min in the table): these are the best optima found, not proven global.
  metrics: [ee_speed_final, ee_speed_replay, replay_speed_error, vsa_motor_work, vsa_stiffness_work, vsa_s_min, vsa_s_max, control_switches, vsa_switches, proximo_distal, multistart_speed_min, multistart_at_best, ipopt_iterations]
  claims:
    - text: With equal bounds, a coupled VSA (K = λ(t)·M(q0)) throws faster than either fixed spring.
      checks:
        - {variant: vsa_coupled_slow, metric: ee_speed_replay, above: fixed_uncoupled}
        - {variant: vsa_coupled_slow, metric: ee_speed_replay, above: fixed_coupled}
        - {variant: vsa_coupled_fast, metric: ee_speed_replay, above: fixed_uncoupled}
        - {variant: vsa_coupled_fast, metric: ee_speed_replay, above: fixed_coupled}
    - text: With equal bounds and the same rate w_max, the coupled VSA throws faster than an uncoupled VSA.
      checks:
        - {variant: vsa_coupled_slow, metric: ee_speed_replay, above: vsa_uncoupled_slow}
        - {variant: vsa_coupled_fast, metric: ee_speed_replay, above: vsa_uncoupled_fast}
    - text: The coupled VSA's throw is proximo-distal (the links peak in order down the chain).
      checks:
        - {variant: vsa_coupled_slow, metric: proximo_distal, min: 1}
        - {variant: vsa_coupled_fast, metric: proximo_distal, min: 1}
