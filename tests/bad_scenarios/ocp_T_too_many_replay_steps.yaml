# Once ran: T = 1e9 s at a 1 ms timestep asked the replay for 1e12 steps; the worker died of
# std::bad_alloc and Ipopt saw NaN (the bound on duration did not cover T).
model: ../../models/double_pendulum.xml
stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
optimal_control: {T: 1e9, N: 10, theta_dot_max: 2}
