model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
optimal_control: {T: 0.5, N: 10}
motors: {control: velocity_loop, inertia: 0.001, kp: 10, loop_sweep: [10, 1.0e12]}
