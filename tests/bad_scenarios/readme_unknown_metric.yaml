model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
report:
  readme: {label: Fig. 2, numbers: "speed {default.ee_speed_final}"}
