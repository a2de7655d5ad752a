model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
sweep:
  T:
    values: [1, [2]]
    labels: [a, b]
    set: duration
