model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
variants:
  a: {}
  a: {duration: 2}
