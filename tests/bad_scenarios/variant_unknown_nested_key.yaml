model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
variants:
  a:
    initial: {qdd: [0, 0]}
