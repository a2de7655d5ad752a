model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
initial:
  q: {joint1: 0.1, joint1: 0.2}
