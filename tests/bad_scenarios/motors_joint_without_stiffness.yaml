model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50, joints: [joint1]}
motors: {control: free, inertia: 0.1, joints: [joint2]}
