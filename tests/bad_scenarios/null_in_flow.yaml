model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
initial: {q: , qd: [0, 0]}
