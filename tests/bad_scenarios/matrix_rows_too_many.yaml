model: ../../models/double_pendulum.xml
stiffness:
  law: matrix
  K: [&row [10, 0], *row, *row, *row, *row]
