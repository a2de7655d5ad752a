model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 1, k: 2}
