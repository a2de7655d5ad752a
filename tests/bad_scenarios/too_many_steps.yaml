model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
duration: 1000000
timestep: 0.000001
record: {rate: 1000000}
