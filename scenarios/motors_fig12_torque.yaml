# Beyond the paper (issue 29): Fig. 12's shoulder/elbow throw with torque-controlled motors,
# B θ̈ + K(θ − q) = τ (Eq. 9), |τ_i| ≤ 50 N·m, |θ̇| ≤ θ̇_max a state bound: the Eq. (13)-(14)
# problem on the full Eq. (8)-(9) dynamics (docs/optimal_control.md, "Real motors"), motors of
# B = 0.1 kg·m² (Menagerie's Panda armature). Ideal motors (θ̇ = u) reach 8.77 m/s coupled and
# 11.12 m/s uncoupled.
description: >-
  Fig. 12 throw with torque-controlled motors: B = 0.1 kg·m², |tau| <= 50 N·m,
  K = 75·M(q0) vs K = diag(75, 75, 75).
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


# Every variant: Ipopt succeeded, defects closed, the replay within 1e-3 of the optimiser's speed
# (measured ≤ 2.3e-5), τ within its limit, θ̇ within 2 % of θ̇_max (measured 2.003 rad/s).
expect:
  ipopt_status: {max: 1}
  constraint_violation: {max: 1.0e-6}
  replay_speed_error: {max: 1.0e-3}
  motor_rate_peak: {max: 2.04}
  motor_tau_peak: {max: 50.000005}
variants:
  c_tau50:
    stiffness: {law: scaled_inertia, lambda: 75, mode: fixed}
    motors: {control: torque, inertia: 0.1, torque_limit: 50}
  u_tau50:
    stiffness: {law: diagonal, k: 75}
    motors: {control: torque, inertia: 0.1, torque_limit: 50}

report:
  readme:
    label: "Real motors: Fig. 12 with torque-controlled motors"
    numbers: "B = 0.1 kg·m², 50 N·m: {c_tau50.ee_speed_final|3} vs {u_tau50.ee_speed_final|3} m/s (coupled vs uncoupled; ideal motors 8.77 vs 11.1)"
  title: "Beyond the paper: real motors — Fig. 12 with torque-controlled motors"
  summary: >-
    With torque-controlled motors (B = 0.1 kg·m², 50 N·m) the shoulder throws reach
    {c_tau50.ee_speed_final|3} m/s coupled and {u_tau50.ee_speed_final|3} m/s uncoupled (ideal
    motors: 8.77 and 11.1): uncoupled stays faster at equal limits; the coupled throw is
    proximo-distal ({c_tau50.proximo_distal|1}), the uncoupled one not ({u_tau50.proximo_distal|1}).
  metrics: [ee_speed_final, ee_speed_replay, replay_speed_error, motor_tau_peak, motor_rate_peak, control_switches, proximo_distal, ipopt_iterations]
  claims:
    - text: With real motors at equal torque limits, coupling gives the faster throw.
      checks:
        - {variant: c_tau50, metric: ee_speed_final, above: u_tau50}
    - text: With torque-controlled motors the coupled throw is still proximo-distal (Fig. 13).
      checks:
        - {variant: c_tau50, metric: proximo_distal, min: 1}
