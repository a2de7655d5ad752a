model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
sweep:
  T:
    values: [1, 2]
    set: duration
    values: [3]
