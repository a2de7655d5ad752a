model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
report:
  claims:
    - text: x
      checks: [{variant: default, metric: wobble, min: 1}]
