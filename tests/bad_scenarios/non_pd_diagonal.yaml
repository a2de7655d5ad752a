model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: [10, -1]}
