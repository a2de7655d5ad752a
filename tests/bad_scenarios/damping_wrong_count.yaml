model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
damping: [1, 2, 3]
