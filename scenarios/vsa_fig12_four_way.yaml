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
