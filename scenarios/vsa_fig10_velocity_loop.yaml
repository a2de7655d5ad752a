# Issue 30 with real motors (issue 29): the variable-stiffness throws of
# scenarios/vsa_fig10_four_way.yaml, optimised with ideal motors (θ̇ = u), replayed through a
# motor velocity loop (Eq. 11), τ = K_P(θ̇_d − θ̇), on motors of inertia B = 0.1 kg·m² (Eq. 9),
# motors at rest at t = 0. The springs are K(s(t)) on both sides: on the links K(s)(θ − q), on
# the motors −K(s)(θ − q) (ocp/vsa_spring.h feeding stiffness/motor_side.h). loop_sweep.csv
# replays each optimum over K_P against the ideal replay of the same optimum. Two starts a
# design: the check is the loop's convergence on the optimum found, not the optimum itself
# (the four-way file's eight starts find the best throws).
description: >-
  Variable stiffness with real motors: Fig. 10's coupled and uncoupled VSA throws (slow and
  fast) replayed through a motor velocity loop, B = 0.1 kg·m², K_P from 10 to 3000 N·m·s/rad.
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
  multistart: 2
expect:
  ipopt_status: {max: 1}
  # first order (Tikhonov): the speed error falls as ε = 1/K_P, as with a fixed spring (0.97-1.04)
  loop_convergence_rate: {min: 0.8, max: 1.2}

variants:
  vsa_coupled_slow:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    optimal_control: {vsa: {kind: coupled, min: 25, max: 100, w_max: 50}}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [10, 30, 100, 300, 1000, 3000]}
  vsa_uncoupled_slow:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
    optimal_control: {vsa: {kind: uncoupled_common, min: 27.924, max: 111.696, w_max: 55.848}}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [10, 30, 100, 300, 1000, 3000]}
  vsa_coupled_fast:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    optimal_control: {vsa: {kind: coupled, min: 25, max: 100, w_max: 1000}}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [10, 30, 100, 300, 1000, 3000]}
  vsa_uncoupled_fast:
    stiffness: {law: uncoupled_twin, lambda: 50, match: frobenius}
    optimal_control: {vsa: {kind: uncoupled_common, min: 27.924, max: 111.696, w_max: 1116.96}}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [10, 30, 100, 300, 1000, 3000]}

report:
  readme:
    label: "Variable stiffness through a velocity loop (Fig. 10)"
    numbers: "speed error ∝ ε^{vsa_coupled_slow.loop_convergence_rate|3} … ε^{vsa_uncoupled_fast.loop_convergence_rate|3}; K_P = 100: coupled slow {vsa_coupled_slow.ee_speed_replay|3} of {vsa_coupled_slow.motor_ee_speed_ideal|3} m/s, fast {vsa_coupled_fast.ee_speed_replay|3} of {vsa_coupled_fast.motor_ee_speed_ideal|3}"
  title: "Beyond the paper: variable stiffness — through a finite velocity loop"
  summary: >-
    The VSA optima (ideal motors) replayed through a velocity loop on motors of
    B = 0.1 kg·m², the spring K(s(t)) acting on links and motors alike, converge to their
    ideal replays at first order in ε = 1/K_P: the speed error falls as
    ε^{vsa_coupled_slow.loop_convergence_rate|3} (coupled, slow),
    ε^{vsa_uncoupled_slow.loop_convergence_rate|3} (uncoupled, slow),
    ε^{vsa_coupled_fast.loop_convergence_rate|3} (coupled, fast) and
    ε^{vsa_uncoupled_fast.loop_convergence_rate|3} (uncoupled, fast). At K_P = 100 N·m·s/rad the
    throws lose {vsa_coupled_slow.motor_speed_error|2}, {vsa_uncoupled_slow.motor_speed_error|2},
    {vsa_coupled_fast.motor_speed_error|2} and {vsa_uncoupled_fast.motor_speed_error|2} of their
    speed. Within 1 % of the ideal speed needs K_P = {vsa_coupled_slow.loop_kp_speed_1pct|4} and a
    peak motor torque of {vsa_coupled_slow.loop_tau_peak_1pct|4} N·m for the slow coupled design;
    the fast coupled one is still {vsa_coupled_fast.loop_speed_error_max_kp|2} short at
    K_P = 3000: a fast stiffness needs a stiffer loop than a fixed spring does.
  metrics: [ee_speed_final, motor_ee_speed_ideal, ee_speed_replay, motor_speed_error, motor_tau_peak, loop_convergence_rate, loop_kp_speed_1pct, loop_tau_peak_1pct, loop_speed_error_max_kp, vsa_s_min, vsa_s_max]
  claims:
    - text: A variable-stiffness throw through a finite velocity loop converges to its ideal-motor throw at first order in ε = 1/K_P, as a fixed spring's does.
      checks:
        - {variant: vsa_coupled_slow, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: vsa_uncoupled_slow, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: vsa_coupled_fast, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: vsa_uncoupled_fast, metric: loop_convergence_rate, min: 0.8, max: 1.2}
