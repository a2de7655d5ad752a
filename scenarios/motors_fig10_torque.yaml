# Fig. 10's double-pendulum throw (§5.1: T = 1 s, θ̇_max = 2 rad/s, hanging at rest) with real
# motors: torque-controlled, B θ̈ + K(θ − q) = τ (Eq. 9), |τ_i| ≤ torque_limit, |θ̇| ≤ θ̇_max a
# state bound: the Eq. (13)-(14) problem on the full Eq. (8)-(9) dynamics (docs/optimal_control.md,
# "Real motors"). Motor inertia B = 0.1 kg·m² on both joints; two torque limits. The paper's
# ideal motors (θ̇ = u) reach 8.06 m/s coupled and 8.98 m/s uncoupled.
description: >-
  Fig. 10 throw with torque-controlled motors: B = 0.1 kg·m², |tau| <= 10 or 50 N·m,
  K = 50·M(q0) (c) vs K = diag(50, 50) (u).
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
# Every variant: Ipopt succeeded, the defects closed, the replay on the motor-side model
# (θ, θ̇ as MuJoCo activations, τ held as each step's mean) within 1e-3 of the optimiser's
# speed (measured 9e-6 to 3.3e-4), τ within its limit at every step (1e-7: Ipopt's relaxed
# bounds), θ̇ within 2 % of θ̇_max (a state, bounded between the points through its cubic's
# Bernstein points; the 1 ms replay measured at most 2.004 rad/s).
expect:
  ipopt_status: {max: 1}
  constraint_violation: {max: 1.0e-6}
variants:
  c_tau10:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: torque, inertia: 0.1, torque_limit: 10}
    # measured 3.622 m/s: 10 N·m cannot wind the springs far (the ideal throw's spring torques
    # reach tens of N·m), so the limit, not θ̇_max, sets the speed
    expect:
      replay_speed_error: {max: 1.0e-3}
      motor_rate_peak: {max: 2.04}
      motor_tau_peak: {max: 10.000001}
      ee_speed_final: {min: 3.5, max: 3.75}
  u_tau10:
    stiffness: {law: diagonal, k: 50}
    motors: {control: torque, inertia: 0.1, torque_limit: 10}
    expect:
      replay_speed_error: {max: 1.0e-3}
      motor_rate_peak: {max: 2.04}
      motor_tau_peak: {max: 10.000001}
      ee_speed_final: {min: 4.3, max: 4.55}   # measured 4.423 m/s
  c_tau50:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: torque, inertia: 0.1, torque_limit: 50}
    expect:
      replay_speed_error: {max: 1.0e-3}
      motor_rate_peak: {max: 2.04}
      motor_tau_peak: {max: 50.000005}
      ee_speed_final: {min: 7.7, max: 8.06}   # measured 7.877 m/s; the ideal motor's 8.059 above
  u_tau50:
    stiffness: {law: diagonal, k: 50}
    motors: {control: torque, inertia: 0.1, torque_limit: 50}
    expect:
      replay_speed_error: {max: 1.0e-3}
      motor_rate_peak: {max: 2.04}
      motor_tau_peak: {max: 50.000005}
      ee_speed_final: {min: 8.6, max: 8.98}   # measured 8.757 m/s; the ideal motor's 8.977 above

  # the limit: a light motor (B = 0.01 kg·m²) with torque to spare (200 N·m) is nearly the
  # ideal one, θ̇ = u: measured 8.0439 against 8.0591 m/s coupled (−0.19 %), 8.9427 against
  # 8.9771 uncoupled (−0.38 %); 0.5 % bounds that gap (the Bernstein bound on θ̇'s cubic is
  # conservative, docs/optimal_control.md). Its own mode √(K/B) ≈ 70 rad/s is coarse on the
  # 10 ms grid (ωh ≈ 0.7), so the replay rings: θ̇ reached 2.65 rad/s and the speed differs by
  # 0.8 % (uncoupled); the 2 % replay gate of the ideal throws applies.
  c_limit:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: torque, inertia: 0.01, torque_limit: 200}
    expect:
      replay_speed_error: {max: 0.02}
      ee_speed_final: {min: 8.019, max: 8.0592}
  u_limit:
    stiffness: {law: diagonal, k: 50}
    motors: {control: torque, inertia: 0.01, torque_limit: 200}
    expect:
      replay_speed_error: {max: 0.02}
      ee_speed_final: {min: 8.932, max: 8.9772}

# The paper's implied claim, at equal motor limits (judged by `xstiff report`, not gated).
report:
  readme:
    label: "Real motors: Fig. 10 with torque-controlled motors"
    numbers: "B = 0.1 kg·m²: 10 N·m {c_tau10.ee_speed_final|3} vs {u_tau10.ee_speed_final|3} m/s, 50 N·m {c_tau50.ee_speed_final|3} vs {u_tau50.ee_speed_final|3} (coupled vs uncoupled); B = 0.01, 200 N·m: {c_limit.ee_speed_final|4} vs {u_limit.ee_speed_final|4}, the θ̇ = u limit 8.059 vs 8.977"
  title: "Beyond the paper: real motors — Fig. 10 with torque-controlled motors"
  summary: >-
    Optimised on the full Eq. (8)-(9) dynamics with the motor torque as control, the throw
    tends to the ideal-motor optimum as the motors get light and strong: B = 0.01 kg·m²,
    200 N·m reach {c_limit.ee_speed_final|5} m/s coupled and {u_limit.ee_speed_final|5}
    uncoupled, against 8.0591 and 8.9771 with θ̇ = u. With B = 0.1 kg·m² a torque limit binds:
    {c_tau50.ee_speed_final|3} against {u_tau50.ee_speed_final|3} m/s at 50 N·m,
    {c_tau10.ee_speed_final|3} against {u_tau10.ee_speed_final|3} at 10 N·m (coupled against
    uncoupled). The uncoupled throw stays the faster one at equal motor limits.
  metrics: [ee_speed_final, ee_speed_replay, replay_speed_error, motor_tau_peak, motor_rate_peak, control_switches, ipopt_iterations]
  claims:
    - text: As the motors get lighter and stronger, the torque-controlled throw tends to the ideal-motor (θ̇ = u) optimum.
      checks:
        - {variant: c_limit, metric: ee_speed_final, min: 8.019, max: 8.0592}
        - {variant: u_limit, metric: ee_speed_final, min: 8.932, max: 8.9772}
    - text: With real motors at equal torque limits, coupling gives the faster throw.
      checks:
        - {variant: c_tau10, metric: ee_speed_final, above: u_tau10}
        - {variant: c_tau50, metric: ee_speed_final, above: u_tau50}
  note: >-
    Measured: the uncoupled throw stays the faster one with real motors, at every torque limit
    and motor inertia tried (docs/optimal_control.md, "Real motors"): 4.42 vs 3.62 m/s at
    10 N·m, 8.76 vs 7.88 m/s at 50 N·m.
