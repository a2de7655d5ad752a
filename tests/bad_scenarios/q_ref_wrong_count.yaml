model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 5, q_ref: [0]}
