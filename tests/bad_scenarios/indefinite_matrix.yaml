model: ../../models/double_pendulum.xml
stiffness: {law: matrix, K: [[10, 20], [20, 10]]}
