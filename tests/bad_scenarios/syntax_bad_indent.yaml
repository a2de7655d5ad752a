model: ../../models/double_pendulum.xml
initial:
  q: [0, 0]
 qd: [1, 1]
stiffness: {law: diagonal, k: 50}
