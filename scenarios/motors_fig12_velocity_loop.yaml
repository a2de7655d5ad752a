# Beyond the paper (issue 29): the singular-perturbation check of Eq. (11)-(12) on Fig. 12.
# Each variant solves the Fig. 12 throw as shipped (ideal motors, θ̇ = u) and replays its
# optimal u through a finite motor velocity loop τ = K_P(θ̇_d − θ̇) on motors of inertia
# B = 0.1 kg·m² (Menagerie's Panda armature), motors at rest at t = 0: the run's own replay at
# K_P = 100 N·m·s/rad, loop_sweep.csv over K_P, each against the ideal replay of that optimum.
description: >-
  Fig. 12 with real motors: the optimal u replayed through a motor velocity loop (Eq. 11) on
  motors of inertia B = 0.1 kg·m², K_P from 10 to 3000 N·m·s/rad.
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


variants:
  coupled_b01:
    stiffness: {law: scaled_inertia, lambda: 75, mode: fixed}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [10, 30, 100, 300, 1000, 3000]}
    expect:
      ipopt_status: {max: 1}
      # first order (Tikhonov): the speed error falls as ε = 1/K_P; measured ≈ 1.0
      loop_convergence_rate: {min: 0.8, max: 1.2}
  uncoupled_b01:
    stiffness: {law: diagonal, k: 75}
    motors: {control: velocity_loop, inertia: 0.1, kp: 100, loop_sweep: [10, 30, 100, 300, 1000, 3000]}
    expect:
      ipopt_status: {max: 1}
      loop_convergence_rate: {min: 0.8, max: 1.2}

report:
  readme:
    label: "Real motors: Fig. 12 through a velocity loop"
    numbers: "speed error ∝ ε^{coupled_b01.loop_convergence_rate|2} (uncoupled ε^{uncoupled_b01.loop_convergence_rate|2}); K_P = 100: {coupled_b01.ee_speed_replay|3} vs {uncoupled_b01.ee_speed_replay|3} m/s; coupled link order as ideal from K_P = {coupled_b01.loop_kp_sequence|4}; within 1 % from K_P = {coupled_b01.loop_kp_speed_1pct|4}"
  title: "Beyond the paper: real motors — Fig. 12 through a finite velocity loop"
  summary: >-
    Through a motor velocity loop (B = 0.1 kg·m²) the shoulder's ideal-motor optimum converges
    at first order too: ε^{coupled_b01.loop_convergence_rate|2} coupled,
    ε^{uncoupled_b01.loop_convergence_rate|2} uncoupled. At K_P = 100 N·m·s/rad the throws reach
    {coupled_b01.ee_speed_replay|3} and {uncoupled_b01.ee_speed_replay|3} m/s (ideal
    {coupled_b01.motor_ee_speed_ideal|3} and {uncoupled_b01.motor_ee_speed_ideal|3}): uncoupled
    is still faster. The coupled arm's order of link speed peaks, Fig. 13's sequence, is the
    ideal one only from K_P = {coupled_b01.loop_kp_sequence|4} on; 1 % of the ideal speed needs
    K_P = {coupled_b01.loop_kp_speed_1pct|4} and {coupled_b01.loop_tau_peak_1pct|4} N·m.
  metrics: [ee_speed_final, motor_ee_speed_ideal, ee_speed_replay, motor_speed_error, motor_tau_peak, motor_peak_order_same, loop_convergence_rate, loop_kp_speed_1pct, loop_tau_peak_1pct, loop_kp_sequence, loop_tau_peak_max_kp, loop_speed_error_max_kp]
  claims:
    - text: As ε = 1/K_P → 0 the throw through a finite velocity loop converges to the ideal-motor throw (θ̇ = u) at first order.
      checks:
        - {variant: coupled_b01, metric: loop_convergence_rate, min: 0.8, max: 1.2}
        - {variant: uncoupled_b01, metric: loop_convergence_rate, min: 0.8, max: 1.2}
    - text: A loop that keeps the throw within 1 % of the ideal speed needs a peak motor torque within the Panda's 87 N·m (joints 1-4).
      checks:
        - {variant: coupled_b01, metric: loop_tau_peak_1pct, max: 87}
        - {variant: uncoupled_b01, metric: loop_tau_peak_1pct, max: 87}
    - text: At K_P = 100 N·m·s/rad the uncoupled throw is still the faster one (the ideal-motor finding of Fig. 12).
      checks:
        - {variant: uncoupled_b01, metric: ee_speed_replay, above: coupled_b01}
    - text: At K_P = 100 N·m·s/rad the coupled throw keeps the ideal throw's order of link speed peaks (Fig. 13's sequence).
      checks:
        - {variant: coupled_b01, metric: motor_peak_order_same, min: 1}
