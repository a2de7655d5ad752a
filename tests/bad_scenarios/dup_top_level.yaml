model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
duration: 1
duration: 2
