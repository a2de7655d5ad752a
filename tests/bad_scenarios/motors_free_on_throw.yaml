model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
optimal_control: {T: 0.5, N: 10}
motors: {control: free, inertia: 0.1}
