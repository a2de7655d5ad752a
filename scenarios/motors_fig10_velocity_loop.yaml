# Beyond the paper (issue 29): the singular-perturbation check of Eq. (11)-(12) on Fig. 10.
# Each variant solves the Fig. 10 throw as shipped (ideal motors, θ̇ = u) and replays its
# optimal u as the command θ̇_d of a finite motor velocity loop, τ = K_P(θ̇_d − θ̇), on motors of
# inertia B (Eq. 9), motors at rest at t = 0. The run's own replay (timeseries.csv) is at
# K_P = 100 N·m·s/rad; loop_sweep.csv replays the same optimum over K_P, each against the ideal
# replay of that optimum. B spans 0.01-1 kg·m² (Menagerie's Panda carries 0.1 on every joint).
# The sweep stops where the loop's pole K_P/B would need steps below ~1e-5 s.
description: >-
  Fig. 10 with real motors: the optimal u replayed through a motor velocity loop (Eq. 11) on
  motors of inertia B = 0.01, 0.1, 1 kg·m², K_P from 1 to 3000 N·m·s/rad.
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


variants:
  coupled_b001:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: velocity_loop, inertia: 0.01, kp: 100, loop_sweep: [1, 3, 10, 30, 100, 300]}
    expect:
      ipopt_status: {max: 1}
      # first order (Tikhonov): the speed error falls as ε = 1/K_P; measured 0.97-1.04
      loop_convergence_rate: {min: 0.8, max: 1.2}
  uncoupled_b001:
    stiffness: {law: diagonal, k: 50}
    motors: {control: velocity_loop, inertia: 0.01, kp: 100, loop_sweep: [1, 3, 10, 30, 100, 300]}
    expect:
      ipopt_status: {max: 1}
      # first order (Tikhonov): the speed error falls as ε = 1/K_P; measured 0.97-1.04
      loop_convergence_rate: {min: 0.8, max: 1.2}
  coupled_b01:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [1, 3, 10, 30, 100, 300, 1000, 3000]}
    expect:
      ipopt_status: {max: 1}
      # first order (Tikhonov): the speed error falls as ε = 1/K_P; measured 0.97-1.04
      loop_convergence_rate: {min: 0.8, max: 1.2}
  uncoupled_b01:
    stiffness: {law: diagonal, k: 50}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [1, 3, 10, 30, 100, 300, 1000, 3000]}
    expect:
      ipopt_status: {max: 1}
      # first order (Tikhonov): the speed error falls as ε = 1/K_P; measured 0.97-1.04
      loop_convergence_rate: {min: 0.8, max: 1.2}
  coupled_b1:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: velocity_loop, inertia: 1, kp: 100, loop_sweep: [1, 3, 10, 30, 100, 300, 1000, 3000]}
    expect:
      ipopt_status: {max: 1}
      # first order (Tikhonov): the speed error falls as ε = 1/K_P; measured 0.97-1.04
      loop_convergence_rate: {min: 0.8, max: 1.2}
  uncoupled_b1:
    stiffness: {law: diagonal, k: 50}
    motors: {control: velocity_loop, inertia: 1, kp: 100, loop_sweep: [1, 3, 10, 30, 100, 300, 1000, 3000]}
    expect:
      ipopt_status: {max: 1}
      # first order (Tikhonov): the speed error falls as ε = 1/K_P; measured 0.97-1.04
      loop_convergence_rate: {min: 0.8, max: 1.2}

report:
  readme:
    label: "Real motors: Fig. 10 through a velocity loop"
    numbers: "speed error ∝ ε^{coupled_b01.loop_convergence_rate|2} (uncoupled ε^{uncoupled_b01.loop_convergence_rate|2}); K_P = 100: {coupled_b01.ee_speed_replay|3} vs {uncoupled_b01.ee_speed_replay|3} m/s (ideal {coupled_b01.motor_ee_speed_ideal|3} vs {uncoupled_b01.motor_ee_speed_ideal|3}); within 1 % from K_P = {coupled_b01.loop_kp_speed_1pct|4}, peak torque {coupled_b01.loop_tau_peak_1pct|4} N·m (Panda: 87)"
  title: "Beyond the paper: real motors — Fig. 10 through a finite velocity loop"
  summary: >-
    The ideal-motor optimum (θ̇ = u, Eq. 12) replayed through a motor velocity loop (Eq. 11)
    converges to the ideal throw at first order in ε = 1/K_P: the speed error falls as
    ε^{coupled_b01.loop_convergence_rate|2} coupled and ε^{uncoupled_b01.loop_convergence_rate|2}
    uncoupled (B = 0.1 kg·m²; ε^{coupled_b1.loop_convergence_rate|2} and
    ε^{uncoupled_b1.loop_convergence_rate|2} at B = 1). At K_P = 100 N·m·s/rad the throws lose
    {coupled_b01.motor_speed_error|2} and {uncoupled_b01.motor_speed_error|2} of their speed
    ({coupled_b01.ee_speed_replay|3} and {uncoupled_b01.ee_speed_replay|3} m/s against
    {coupled_b01.motor_ee_speed_ideal|3} and {uncoupled_b01.motor_ee_speed_ideal|3}); the
    uncoupled throw stays the faster one and the coupled one keeps its link order. Within 1 %
    of the ideal speed needs K_P = {coupled_b01.loop_kp_speed_1pct|4} and a peak motor torque of
    {coupled_b01.loop_tau_peak_1pct|4} N·m, set by the start from rest (K_P·|u(0)|), against the
    Panda's 87 N·m: the θ̇ = u idealisation is far from a real drive of that class.
  metrics: [ee_speed_final, motor_ee_speed_ideal, ee_speed_replay, motor_speed_error, motor_tau_peak, loop_convergence_rate, loop_kp_speed_1pct, loop_tau_peak_1pct, loop_kp_sequence, loop_tau_peak_max_kp, loop_speed_error_max_kp]
  claims:
    - text: As ε = 1/K_P → 0 the throw through a finite velocity loop converges to the ideal-motor throw (θ̇ = u) at first order.
      checks:
        - {variant: coupled_b001, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: uncoupled_b001, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: coupled_b01, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: uncoupled_b01, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: coupled_b1, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: uncoupled_b1, metric: loop_convergence_rate, min: 0.8, max: 1.2}
    - text: A loop that keeps the throw within 1 % of the ideal speed needs a peak motor torque within the Panda's 87 N·m (joints 1-4).
      checks:
        - {variant: coupled_b001, metric: loop_tau_peak_1pct, max: 87}
        - {variant: uncoupled_b001, metric: loop_tau_peak_1pct, max: 87}
        - {variant: coupled_b01, metric: loop_tau_peak_1pct, max: 87}
        - {variant: uncoupled_b01, metric: loop_tau_peak_1pct, max: 87}
        - {variant: coupled_b1, metric: loop_tau_peak_1pct, max: 87}
        - {variant: uncoupled_b1, metric: loop_tau_peak_1pct, max: 87}
    - text: At K_P = 100 N·m·s/rad the uncoupled throw is still the faster one (the ideal-motor finding of Fig. 10).
      checks:
        - {variant: uncoupled_b001, metric: ee_speed_replay, above: coupled_b001}
        - {variant: uncoupled_b01, metric: ee_speed_replay, above: coupled_b01}
        - {variant: uncoupled_b1, metric: ee_speed_replay, above: coupled_b1}
    - text: At K_P = 100 N·m·s/rad the coupled throw keeps the ideal throw's order of link speed peaks (proximo-distal).
      checks:
        - {variant: coupled_b001, metric: motor_peak_order_same, min: 1}
        - {variant: coupled_b01, metric: motor_peak_order_same, min: 1}
        - {variant: coupled_b1, metric: motor_peak_order_same, min: 1}
