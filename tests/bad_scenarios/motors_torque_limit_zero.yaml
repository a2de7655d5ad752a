model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
initial: {q: [0, 0]}
motors: {control: torque, inertia: 0.1, torque_limit: [5, 0]}
optimal_control: {T: 0.5, N: 10}
