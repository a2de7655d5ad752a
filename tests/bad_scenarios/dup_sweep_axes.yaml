model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
sweep:
  duration: [1, 2]
  duration: [3]
