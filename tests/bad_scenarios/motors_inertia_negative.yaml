model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
motors: {control: free, inertia: [0.1, -0.1]}
