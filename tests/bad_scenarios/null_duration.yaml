model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
duration:
timestep: 0.001
