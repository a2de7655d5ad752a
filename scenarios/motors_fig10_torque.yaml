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
  replay_speed_error: {max: 1.0e-3}
  motor_rate_peak: {max: 2.04}
variants:
  c_tau10:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: torque, inertia: 0.1, torque_limit: 10}
    # measured 3.622 m/s: 10 N·m cannot wind the springs far (the ideal throw's spring torques
    # reach tens of N·m), so the limit, not θ̇_max, sets the speed
    expect:
      motor_tau_peak: {max: 10.000001}
      ee_speed_final: {min: 3.5, max: 3.75}
  u_tau10:
    stiffness: {law: diagonal, k: 50}
    motors: {control: torque, inertia: 0.1, torque_limit: 10}
    expect:
      motor_tau_peak: {max: 10.000001}
      ee_speed_final: {min: 4.3, max: 4.55}   # measured 4.423 m/s
  c_tau50:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    motors: {control: torque, inertia: 0.1, torque_limit: 50}
    expect:
      motor_tau_peak: {max: 50.000005}
      ee_speed_final: {min: 7.7, max: 8.06}   # measured 7.877 m/s; the ideal motor's 8.059 above
  u_tau50:
    stiffness: {law: diagonal, k: 50}
    motors: {control: torque, inertia: 0.1, torque_limit: 50}
    expect:
      motor_tau_peak: {max: 50.000005}
      ee_speed_final: {min: 8.6, max: 8.98}   # measured 8.757 m/s; the ideal motor's 8.977 above

# The paper's implied claim, at equal motor limits (judged by `xstiff report`, not gated).
report:
  title: Double-pendulum throw with torque-controlled motors (beyond the paper)
  metrics: [ee_speed_final, motor_tau_peak, motor_rate_peak, control_switches, ipopt_iterations]
  claims:
    - text: With real motors at equal torque limits, coupling gives the faster throw.
      checks:
        - {variant: c_tau10, metric: ee_speed_final, above: u_tau10}
        - {variant: c_tau50, metric: ee_speed_final, above: u_tau50}
  note: >-
    Measured: the uncoupled throw stays the faster one with real motors, at every torque limit
    and motor inertia tried (docs/optimal_control.md, "Real motors"): 4.42 vs 3.62 m/s at
    10 N·m, 8.76 vs 7.88 m/s at 50 N·m.
