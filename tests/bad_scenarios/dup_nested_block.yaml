model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
initial:
  q: [0, 0]
  q: [1, 1]
