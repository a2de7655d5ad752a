model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
report:
  claims:
    - text: one resonance
      checks: [{variant: default, metric: freq_spread, max: 0.01}]
  readme: {label: Fig. 2, numbers: "holds at {holds 1}"}
