model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
sweep:
  duration: [1, 2]
report:
  claims:
    - text: x
      checks: [{variant: default, metric: fit_mean, min: 1}]
