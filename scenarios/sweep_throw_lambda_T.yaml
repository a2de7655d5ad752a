# A sweep over the coupling scale λ and the final time T of the double-pendulum throw
# (Fig. 10 setting, θ̇_max = 2 rad/s): where does K = λ·M(q0) beat K = diag(λ, λ), and where not?
# Each (λ, T) has a coupled (c) and an uncoupled (u) variant; compare ee_speed_final pairwise in
# comparison.md. Four starts per solve (the Fig. 10 file uses eight) keep the 24 solves near
# half a minute; a start count that finds a better optimum can only raise a speed.
# The expectations are the solver's success and the replay agreement only: the speed ordering
# itself is the finding this sweep reports (docs/optimal_control.md), not a pass/fail claim.
description: >-
  λ × T sweep of the double-pendulum throw: K = λ·M(q0) (c) vs K = diag(λ, λ) (u),
  λ ∈ {10, 25, 50, 100} 1/s², T ∈ {0.5, 0.75, 1.0} s, theta_dot_max = 2 rad/s.
model: ../models/double_pendulum.xml
timestep: 0.001
integrator: RK4
gravity: true
initial:
  q: [0, 0]
optimal_control:
  N: 100
  theta_dot_max: 2.0
  objective: speed
  hessian: exact
  guess: random
  seed: 1
  multistart: 4
expect:
  ipopt_status: {max: 1}            # 0 Solve_Succeeded, 1 Solved_To_Acceptable_Level
  constraint_violation: {max: 1.0e-6}
  replay_speed_error: {max: 0.02}   # the issue's 2 % replay agreement
# Not bounded, measured (docs/optimal_control.md): the uncoupled throw is faster in all 12
# cells (coupled/uncoupled 0.69-0.96); at λ = 10 with T ≤ 0.75 s and at λ = 25, T = 0.5 s the
# coupled throw does not even beat a rigid arm (ee_speed_ratio < 1).

# The grid: every variant at every (λ, T), 24 runs named c_lambda=10_T=0.5 ... u_lambda=100_T=1.0.
# λ goes to K = λ·M(q0) in c and to both diagonal entries in u.
variants:
  c:
    stiffness: {law: scaled_inertia, lambda: 10, mode: fixed}
  u:
    stiffness: {law: diagonal, k: 10}
sweep:
  lambda:
    values: [10, 25, 50, 100]
    set: {c: stiffness.lambda, u: stiffness.k}
  optimal_control.T: [0.5, 0.75, 1.0]

# The claim behind §5 tested across stiffness and duration (judged by `xstiff report`).
report:
  readme:
    label: "λ × T sweep (beyond)"
    numbers: "the coupled throw is the faster in {holds 1} cells: coupling buys coordination, not speed"
  title: Throw speed over λ and T, coupled vs uncoupled (beyond the paper)
  metrics: [ee_speed_final, ee_speed_ratio, control_switches, proximo_distal]
  claims:
    - text: Coupling gives the faster throw, at every stiffness and duration.
      checks:
        - {variant: c, metric: ee_speed_final, above: u}   # at every grid point
