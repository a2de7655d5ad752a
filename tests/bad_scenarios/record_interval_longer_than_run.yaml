model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
duration: 0.5
record: {rate: 1}
