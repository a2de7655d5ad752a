# Beyond the paper: the optimal throw of a 7-joint arm (issue 27, goal 5). The Panda's links
# (models/panda.xml, the menagerie's inertias: ../shared/reference/panda.md) with every joint
# elastic, from rest at the `home` keyframe with θ0 balancing gravity, T = 0.5 s, N = 100, one
# start. |θ̇| ≤ 2.175 rad/s, the Panda's joint 1-4 velocity limit (joints 5-7 allow 2.61; the
# bound is one value). K = 50·M(q0) (coupled) vs diag(50) (uncoupled). The joint ranges hold at
# every grid point (the model's, the default q_min/q_max) and, as replay_constraint_steps says,
# at every 1 ms step of the MuJoCo replay between them.
#
# Not a real Panda: its joints are stiff, and its torque limits (87 N·m on joints 1-4, 12 N·m
# on 5-7) would not hold the springs' torques K(θ − q) of either throw (measured: up to 59 N·m
# at joint 4 and 42 N·m at joint 6 uncoupled). It is a 7-DoF arm with the Panda's inertia, the
# size of problem the issue asks the solver to handle.
description: >-
  7-joint throw: the Panda's links with elastic joints from `home`, T = 0.5 s,
  theta_dot_max = 2.175 rad/s, K = 50·M(q0) vs K = diag(50).
model: ../models/panda.xml
timestep: 0.001
integrator: RK4
gravity: true
initial:
  q: [0, 0, 0, -1.57079, 0, 1.57079, -0.7853]
record: {site: ee}
optimal_control:
  T: 0.5
  N: 100
  theta_dot_max: 2.175
  objective: speed
  hessian: exact
  guess: random
  seed: 1
  multistart: 1

# Both: Ipopt succeeded, the defects are closed, the replay reaches the optimiser's speed within
# the 2 % of Figs. 10-12, and no joint limit acted in the replay (the ranges held between the
# grid points too).
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    expect:
      ipopt_status: {max: 1}
      constraint_violation: {max: 1.0e-6}
      replay_speed_error: {max: 0.02}
      replay_constraint_steps: {max: 0}
      # 6.47 m/s from seed 1 (one start: a local optimum); the band is disjoint from the
      # uncoupled throw's 10.6, so a reversal of the order fails here
      ee_speed_final: {min: 6.2, max: 6.8}
      # bang-bang (98 % of the grid at ±θ̇_max), 11 switches over seven joints
      control_at_bound_fraction: {min: 0.9}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
    expect:
      ipopt_status: {max: 1}
      constraint_violation: {max: 1.0e-6}
      replay_speed_error: {max: 0.02}
      replay_constraint_steps: {max: 0}
      # 10.6 m/s: the wrist joints whip at their own fast modes (joint 7 up to 58 rad/s)
      ee_speed_final: {min: 9.5}
      control_at_bound_fraction: {min: 0.9}

# The paper's claims on seven joints (judged by `xstiff report`, not gated).
report:
  readme:
    label: "7-joint throw (Panda links, beyond the paper)"
    numbers: "coupled {coupled.control_switches|2} switches, uncoupled {uncoupled.control_switches|2}; uncoupled faster ({uncoupled.ee_speed_final|3} vs {coupled.ee_speed_final|3} m/s); proximo-distal: {coupled.proximo_distal|1} (coupled); one start solved in {coupled.ipopt_iterations|2} iterations"
  title: "Beyond the paper: a 7-joint throw"
  metrics: [ee_speed_final, ee_speed_rigid_bound, control_switches, control_at_bound_fraction, proximo_distal, kinetic_fraction_final, replay_speed_error, replay_constraint_steps, ipopt_status, ipopt_iterations]
  claims:
    - text: With K = 50·M(q0) the optimal throw is bang-bang.
      checks:
        - {variant: coupled, metric: control_at_bound_fraction, min: 0.9}
    - text: With K = 50·M(q0) the throw is a proximo-distal sequence (each link peaks after the one before it).
      checks:
        - {variant: coupled, metric: proximo_distal, min: 1}
    - text: The uncoupled arm is excited at several frequencies, an uncoordinated swing-up (more control switches).
      checks:
        - {variant: uncoupled, metric: control_switches, above: coupled, factor: 1.5}
    - text: Coupling gives the better (faster) throw.
      checks:
        - {variant: coupled, metric: ee_speed_final, above: uncoupled}
  note: >-
    One random start per variant (the issue's size of problem, not a multistart's best). As on
    the double pendulum and the shoulder arm, the uncoupled optimum is the faster one and
    switches more often; on seven joints the coupled throw is no longer a proximo-distal
    sequence by link peak times.
