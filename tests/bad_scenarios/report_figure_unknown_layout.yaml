model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
report:
  figures: [{layout: bars, file: f, variants: [default]}]
