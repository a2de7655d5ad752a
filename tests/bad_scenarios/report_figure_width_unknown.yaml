model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
report:
  figure_width: page
