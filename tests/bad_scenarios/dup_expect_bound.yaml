model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
expect:
  fit_min: {min: 0.1, min: 0.2}
