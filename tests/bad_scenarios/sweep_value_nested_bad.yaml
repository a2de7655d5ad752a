model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
sweep:
  stiffness.k: [10, -5]
