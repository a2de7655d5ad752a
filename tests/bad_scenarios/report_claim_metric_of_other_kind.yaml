model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
report:
  claims:
    - text: x
      checks:
        - {variant: default, metric: ee_speed_final, min: 1}
