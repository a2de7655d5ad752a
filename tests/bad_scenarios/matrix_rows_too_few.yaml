model: ../../models/double_pendulum.xml
stiffness:
  law: matrix
  K: [[10, 0]]
