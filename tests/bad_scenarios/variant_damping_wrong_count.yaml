model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
variants:
  a: {}
  b:
    damping: [1, 2, 3]
