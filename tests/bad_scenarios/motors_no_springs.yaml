model: ../../models/double_pendulum.xml
stiffness: {law: none}
motors: {control: free, inertia: 0.1}
