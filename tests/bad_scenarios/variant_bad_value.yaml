model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
variants:
  a:
    duration: -1
